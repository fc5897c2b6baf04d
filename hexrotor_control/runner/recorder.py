"""A run's series: the :class:`Recorder` a runner writes each tick into, and the series derived from its fields.

One definition for the single runner, the batched runner and the compiled loop (which writes
the recorder's arrays itself, :mod:`hexrotor_control.runner.loop_kernel`).
"""

from __future__ import annotations

import math

import numpy as np

from hexrotor_sim._jit import cache_depends_on, njit
from hexrotor_sim.plant import rotation
from hexrotor_sim.plant.rotation import quat_to_euler, quat_to_euler_batch


class Recorder:
    """A run's series at the attitude rate, for one run (``batch=None``) or a batch of ``batch``.

    Stored tick-major, (ticks, B, ...) (B = 1 for one run): a tick's values of all samples
    go into a small block (one write per field, in cache), copied into the stored arrays
    every :attr:`CHUNK` ticks. The series are (B, ticks, ...) views of those, and the
    derived ones (Euler angles, errors) are computed once, for the whole batch, at the end.
    """

    CHUNK = 32
    #: the series written each tick: name -> columns (0: one value per tick)
    FIELDS = {
        **{"state": 13, "ref": 6, "force": 3, "setpoint": 4, "filtered": 3, "torque": 3, "rotor_cmd": 6, "saturated": 0},
        **{"att_surface": 3, "pos_surface": 3, "d_hat": 3, "gains": 6},
    }

    def __init__(self, ticks: int, batch: int | None, law: object, position_law: object | None) -> None:
        one = batch is None  # one run: the values written have no batch axis
        batch = batch or 1
        # What write_tick fills every tick needs no initial value (rows past a run's end are
        # never read); what it never fills stays NaN. k1, k2 only for an adaptive-gain law.
        never = {
            "ref": position_law is None,
            "att_surface": not hasattr(law, "sliding_surface"),
            "pos_surface": not hasattr(position_law, "sliding_surface"),
            "d_hat": not hasattr(position_law, "disturbance_estimate"),
        }
        fields = {k: w for k, w in self.FIELDS.items() if k != "gains" or hasattr(law, "k1")}
        self.live = [k for k in fields if not never.get(k, False)]
        shape = lambda w: (w,) if w else ()  # noqa: E731
        self.big = {k: np.empty((ticks, batch, *shape(w))) if k in self.live else np.full((ticks, batch, *shape(w)), np.nan) for k, w in fields.items()}
        self.block = {k: np.empty((self.CHUNK, batch, *shape(fields[k]))) for k in self.live}
        # each block row's views, made once (one run: without the batch axis, except for one value per tick)
        self.slots = [{k: v[j, 0] if one and v.ndim == 3 else v[j] for k, v in self.block.items()} for j in range(self.CHUNK)]
        self.t = np.empty(ticks)
        self.n = 0  # ticks recorded
        self._k0 = 0  # first tick in the block
        self._rows = 0  # ticks in the block
        self._derived: dict[str, np.ndarray] | None = None

    def add(self, k: int, t: float, state: np.ndarray, ref, pos_loop, att_loop, cmd: np.ndarray) -> None:  # noqa: ANN001
        """Record tick ``k`` (the plant state before it is applied, the loops after they ran)."""
        if self._rows == self.CHUNK:
            self._flush()
        self.t[k] = t
        write_tick(self.slots[self._rows], state, ref, pos_loop, att_loop, cmd)
        self._rows += 1
        self.n = k + 1

    def _flush(self) -> None:
        k0, m = self._k0, self._rows
        for k in self.live:
            self.big[k][k0 : k0 + m] = self.block[k][:m]
        self._k0, self._rows = k0 + m, 0

    def derived(self) -> dict[str, np.ndarray]:
        """Every sample's series over the recorded ticks: ``t`` (n,), the others (B, n, ...)."""
        if self._rows:
            self._flush()
        if self._derived is None:
            n = self.n
            with np.errstate(all="ignore"):  # a finished sample's rows past its end are not read
                self._derived = {"t": self.t[:n], **derive_series({k: v[:n].swapaxes(0, 1) for k, v in self.big.items()})}
        return self._derived

    def series(self, b: int = 0, rows: int | None = None) -> dict[str, np.ndarray]:
        """Sample ``b``'s series over its first ``rows`` ticks, in :func:`simulate`'s layout: views of the batch's arrays."""
        d = self.derived()
        rows = self.n if rows is None else rows
        return {"t": d["t"][:rows].copy(), **{k: v[b, :rows] for k, v in d.items() if k != "t"}}


def write_tick(slots: dict[str, np.ndarray], state: np.ndarray, ref, pos_loop, att_loop, cmd: np.ndarray) -> None:  # noqa: ANN001
    """One tick's values into ``slots`` (one tick's view of each recorded field; shapes (..., columns), one run or a batch)."""
    slots["state"][...] = state
    sp = att_loop.setpoint
    slots["setpoint"].T[...] = (sp.roll, sp.pitch, sp.yaw, sp.thrust)
    slots["filtered"][...] = att_loop.filtered[0]
    slots["torque"][...] = att_loop.torque
    slots["rotor_cmd"][...] = cmd
    slots["saturated"][...] = att_loop.mixer.saturated
    law = att_loop.law
    if "att_surface" in slots:
        slots["att_surface"][...] = law.sliding_surface
    if "gains" in slots:
        row = slots["gains"]
        row[..., :3], row[..., 3:] = law.k1, law.k2
    if ref is not None:
        row = slots["ref"]
        row[..., :3], row[..., 3:] = ref.position, ref.velocity
        slots["force"][...] = pos_loop.force
        plaw = pos_loop.law
        if "pos_surface" in slots:
            slots["pos_surface"][...] = plaw.sliding_surface
        if "d_hat" in slots:
            slots["d_hat"][...] = plaw.disturbance_estimate
    else:
        slots["force"][...] = 0.0


def derive_series(rows: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """A run's series from its recorded fields (:attr:`Recorder.FIELDS`).

    ``rows`` are ``(..., ticks, columns)``: one run, or a batch of runs along leading axes.
    Columns of a field (``position`` of ``state``) are views, not copies; the computed series
    (``euler``, ``pos_error``, ``att_error``) are new arrays.
    """
    state, ref, setpoint = rows["state"], rows["ref"], rows["setpoint"]
    q = state[..., 6:10]
    sp = setpoint[..., :3]
    if all(x.ndim == 3 and x.strides[0] <= x.strides[1] for x in (state, ref, setpoint)):  # a recorder's (B, ticks, ...) views
        euler, att_error, pos_error = _errors(state, ref, setpoint)
    else:
        euler = quat_to_euler_batch(np.ascontiguousarray(q).reshape(-1, 4)).reshape(*q.shape[:-1], 3)
        att_error, pos_error = (euler - sp + np.pi) % (2 * np.pi) - np.pi, state[..., 0:3] - ref[..., :3]
    d = {
        "position": state[..., 0:3],
        "velocity": state[..., 3:6],
        "quaternion": q,
        "euler": euler,
        "angular_velocity": state[..., 10:13],
        "ref_position": ref[..., :3],
        "ref_velocity": ref[..., 3:],
        "pos_error": pos_error,
        "force": rows["force"],
        "setpoint": sp,
        "thrust": setpoint[..., 3],
        "setpoint_filtered": rows["filtered"],
        "att_error": att_error,
        "torque": rows["torque"],
        "rotor_cmd": rows["rotor_cmd"],
        "rotor_saturated": rows["saturated"],
        "att_surface": rows["att_surface"],
        "pos_surface": rows["pos_surface"],
        "disturbance_estimate": rows["d_hat"],
    }
    if "gains" in rows:
        d["k1"], d["k2"] = rows["gains"][..., :3], rows["gains"][..., 3:]
    return d


def _errors(state: np.ndarray, ref: np.ndarray, setpoint: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`derive_series`'s Euler angles, attitude and position errors of a recorder's (B, ticks, ...) views, in one compiled pass.

    The same arithmetic as the numpy expressions (``quat_to_euler``, ``(euler - sp + pi) % 2 pi - pi``,
    ``p - p_ref``) into arrays of the layouts numpy gives them (Euler angles and attitude errors
    (B, ticks, 3), position errors tick-major as its inputs), so what reduces them reduces in the same order.
    """
    nb, nt = state.shape[0], state.shape[1]
    euler, att = np.empty((nb, nt, 3)), np.empty((nb, nt, 3))
    pos = np.empty((nb, nt, 3)) if nb == 1 else np.empty((nt, nb, 3)).swapaxes(0, 1)  # numpy's layouts of p - p_ref
    _errors_into(state, ref, setpoint, 2 * np.pi, euler, att, pos)
    return euler, att, pos


@njit
def _errors_into(state, ref, setpoint, two_pi, euler, att, pos):  # noqa: ANN001, ANN202
    for k in range(state.shape[1]):  # tick-major: the order of the recorder's memory
        for b in range(state.shape[0]):
            r, p, y = quat_to_euler(state[b, k, 6], state[b, k, 7], state[b, k, 8], state[b, k, 9])
            euler[b, k, 0], euler[b, k, 1], euler[b, k, 2] = r, p, y
            for i in range(3):
                att[b, k, i] = (euler[b, k, i] - setpoint[b, k, i] + math.pi) % two_pi - math.pi
                pos[b, k, i] = state[b, k, i] - ref[b, k, i]


cache_depends_on((_errors_into,), (rotation,))
