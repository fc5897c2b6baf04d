"""ROS-free closed-loop runner, with exactly the multirate semantics of the node graph.

Timing (``docs/architecture.md`` has the same protocol for the nodes):

* control ticks at ``t_k = k / attitude_rate`` (k = 0, 1, ...), the plant integrates
  ``1 / (attitude_rate dt)`` fixed steps between ticks with the rotor command held (ZOH);
* at a tick the odometry sample of ``t_k`` is taken (with noise if the scenario has any);
* on every ``attitude_rate / position_rate``-th tick (including t = 0) the reference is
  evaluated at ``t_k`` and the position loop computes a new setpoint from that sample;
* then the attitude loop computes the rotor speeds from the same sample and the latest
  setpoint; they act on ``[t_k, t_k+1)``.

The loop is flown compiled end to end (:mod:`hexrotor_control.runner.compiled`: the same
kernels, the same samples to the last bit) whenever it can be; ``compiled=False`` flies it
tick by tick from Python, the reference ``test_compiled`` holds it to.

Usage::

    hexrotor-run --scenario helix --position-controller ta_smrc --attitude-controller ga_stsmc
"""

from __future__ import annotations

import math
from collections.abc import Collection, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from hexrotor_control.laws.loops import AttitudeLoop, LoopConfig, PositionLoop, check_rates
from hexrotor_control.laws.trajectory import ScenarioReference, attitude_setpoint
from hexrotor_control.laws.types import AttitudeSetpoint
from hexrotor_control.runner.compiled import fly, supported
from hexrotor_sim import metrics as mt
from hexrotor_sim._jit import cache_depends_on, njit
from hexrotor_sim.plant import rotation
from hexrotor_sim.plant.rotation import euler_to_quat, quat_to_euler, quat_to_euler_batch
from hexrotor_sim.plant.vehicle import SimulatedVehicle, nominal_airframe
from hexrotor_sim.scenarios.schema import Scenario, ScenarioError


@dataclass
class RunResult:
    """Outcome of one run: status, time series at the attitude rate, and metrics."""

    scenario: str
    position_controller: str
    attitude_controller: str
    status: str
    series: dict[str, np.ndarray] = field(repr=False)
    metrics: dict[str, float] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        """True when the run reached its end without diverging."""
        return self.status == "ok"

    def save(self, path: str | Path) -> Path:
        """Write the series and metrics to an ``.npz`` file."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        names, values = np.array(list(self.metrics)), np.array(list(self.metrics.values()))
        np.savez_compressed(path, **self.series, metric_names=names, metric_values=values)
        return path


def attitude_command(sp: AttitudeSetpoint) -> tuple[tuple[float, float, float, float], float]:
    """The setpoint as the sim node receives it (``command/attitude`` quaternion, ``command/thrust``): what an ideal-attitude plant holds."""
    return euler_to_quat(float(sp.roll), float(sp.pitch), float(sp.yaw)), float(sp.thrust)


def score_series(series: dict[str, np.ndarray], sc: Scenario, only: Collection[str] | None = None) -> dict[str, float]:
    """Metrics of a run's series under its scenario's settings, with the nominal airframe (empty if too short).

    ``only``: the metrics wanted (:func:`~hexrotor_sim.metrics.score_batch`; all by default).
    """
    return score_series_batch({k: (v if k == "t" else v[None]) for k, v in series.items()}, [sc], only=only)[0]


def score_series_batch(
    series: dict[str, np.ndarray], scenarios: Sequence[Scenario], samples: Sequence[int] | None = None, only: Collection[str] | None = None
) -> dict[int, dict[str, float]]:
    """:func:`score_series` of runs of one time base at once: ``series["t"]`` is (n,), the others (B, n, ...).

    Scores the batch rows ``samples`` (all by default), row ``b`` under ``scenarios[b]``;
    returns their metrics by row. Rows with the same metric settings are scored together.
    ``only``: the metrics wanted (:func:`~hexrotor_sim.metrics.score_batch`; all by default).
    """
    samples = list(range(len(scenarios))) if samples is None else list(samples)
    if len(series["t"]) < 2:
        return {b: {} for b in samples}
    af = nominal_airframe()
    groups: dict[tuple[float, bool], list[int]] = {}
    for b in samples:
        groups.setdefault((scenarios[b].metrics.transient, scenarios[b].is_attitude_only), []).append(b)
    out: dict[int, dict[str, float]] = {}
    for (transient, attitude_only), rows in groups.items():
        everyone = rows == list(range(series["att_error"].shape[0]))  # every row, in order
        part = series if everyone else {k: (v if k == "t" else v[rows]) for k, v in series.items()}  # a copy of those rows
        m = mt.score_batch(part, transient, attitude_only, af.gravity, af.inertia, only)
        for i, b in enumerate(rows):
            out[b] = {k: float(v[i]) for k, v in m.items()}
    return out


def simulate(
    sc: Scenario,
    config: LoopConfig,
    dt: float = 1e-3,
    duration: float | None = None,
    divergence_error: float = 50.0,
    compiled: bool | None = None,
) -> RunResult:
    """Run one scenario closed-loop without ROS.

    Parameters
    ----------
    sc : Scenario
        What to fly.
    config : LoopConfig
        Both loops' parameters (laws and rates).
    dt : float
        Plant step, s; must divide the attitude period.
    duration : float, optional
        Override the scenario's duration, s.
    divergence_error : float
        Position error (m) beyond which the run is stopped as diverged.
    compiled : bool, optional
        Fly the loop compiled end to end (:mod:`hexrotor_control.runner.compiled`, the same
        samples) or tick by tick from Python (False). Default: compiled whenever
        :func:`~hexrotor_control.runner.compiled.supported` says it can.

    Returns
    -------
    RunResult
    """
    if sc.message_faults:
        raise ScenarioError(
            f"scenario {sc.name!r} has message_faults: they act on the node graph's topics, which this runner does not have;"
            f" fly it with hexrotor-bringup --scenario {sc.name}"
        )
    if compiled is None:
        compiled = supported([sc], config) is None
    if compiled:
        rec, _, (status,) = fly([sc], config, dt, divergence_error, single=True, duration=duration)
        series = rec.series()
        res = RunResult(sc.name, config.position["controller"], config.attitude["controller"], status, series)
        res.metrics = score_series(series, sc)
        return res
    af = nominal_airframe()
    veh = SimulatedVehicle(sc, config.attitude_rate, dt, divergence_error)
    if duration is not None:
        veh.ticks = int(round(duration / veh.period))
    pos_loop = None if sc.is_attitude_only else PositionLoop(config, af)
    att_loop = AttitudeLoop(config, af)
    ref_fn = None if sc.is_attitude_only else ScenarioReference(sc.compile())
    every = check_rates(config.position_rate, config.attitude_rate)
    rec = Recorder(veh.ticks, None, att_loop.law, None if pos_loop is None else pos_loop.law)
    status = "ok"
    ref = None
    efficiency = None
    for k in range(veh.ticks):
        t = veh.t
        p, v, q, w = veh.measure()
        eta = np.array(quat_to_euler(*q))
        try:
            if k % every == 0:
                if pos_loop is not None:
                    ref = ref_fn(t)
                    att_loop.set_setpoint(pos_loop.step(p, v, ref))
                else:
                    att_loop.set_setpoint(attitude_setpoint(sc, t, af.mass, af.gravity))
            eff = veh.known_efficiency(t)
            if eff is not None and eff != efficiency:
                att_loop.mixer.set_efficiency(eff)
                efficiency = eff
            cmd = att_loop.step(eta, w)
            rec.add(k, t, veh.plant.state, ref, pos_loop, att_loop, cmd)
            veh.apply(cmd, attitude_command(att_loop.setpoint) if veh.uses_attitude_command else None)
        except (FloatingPointError, ValueError) as exc:
            status = f"diverged at t={t:.3f} s: {exc}"
            break
        reason = veh.health(None if ref is None else ref.position)
        if reason:
            status = f"diverged at t={t:.3f} s: {reason}"
            break
    series = rec.series()
    res = RunResult(sc.name, config.position["controller"], config.attitude["controller"], status, series)
    res.metrics = score_series(series, sc)
    return res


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


SUMMARY = [
    ("pos_max_x", "max ex (m)", "{:.4f}"),
    ("pos_max_y", "max ey (m)", "{:.4f}"),
    ("pos_max_z", "max ez (m)", "{:.4f}"),
    ("pos_rms_x", "rms ex", "{:.4f}"),
    ("pos_rms_y", "rms ey", "{:.4f}"),
    ("pos_rms_z", "rms ez", "{:.4f}"),
    ("att_max_roll_deg", "max e_roll (deg)", "{:.3f}"),
    ("att_max_pitch_deg", "max e_pitch (deg)", "{:.3f}"),
    ("att_max_yaw_deg", "max e_yaw (deg)", "{:.3f}"),
    ("att_settle_roll_s", "settle roll (s)", "{:.3f}"),
    ("att_overshoot_roll_pct", "overshoot roll (%)", "{:.1f}"),
    ("rotor_tv_rate", "rotor TV ((rad/s)/s)", "{:.0f}"),
    ("rotor_saturated_frac", "rotor sat. frac", "{:.3f}"),
]


def format_table(results: list[RunResult], keys: list[tuple[str, str, str]] | None = None) -> str:
    """Markdown table of runs (rows) by metrics (columns)."""
    keys = keys or SUMMARY
    keys = [k for k in keys if any(k[0] in r.metrics for r in results)]
    head = "| scenario | position | attitude | status | " + " | ".join(k[1] for k in keys) + " |"
    sep = "|" + "---|" * (4 + len(keys))
    rows = [head, sep]
    for r in results:
        cells = []
        for key, _, fmt in keys:
            v = r.metrics.get(key)
            cells.append("-" if v is None or (isinstance(v, float) and math.isnan(v)) else fmt.format(v))
        status = r.status if r.ok else r.status.split(":")[0]
        rows.append(f"| {r.scenario} | {r.position_controller} | {r.attitude_controller} | {status} | " + " | ".join(cells) + " |")
    return "\n".join(rows)
