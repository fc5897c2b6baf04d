"""Reference generators: the scenario's reference, minimum-jerk moves to a goal pose, an attitude-only scenario's setpoint, and the reference governor.

The reference governor (:class:`ReferenceGovernor`, ``position_node.governor``) makes a
position reference that starts from the vehicle's state and joins the scenario's.

Beyond the paper, selectable (``governor.enabled``, off in the ``paper`` set); why in
``docs/controllers.md`` ("TA-SMRC under saturation"). A position law whose sliding surface
``S = de + c1 e + c2 sig(e)^(p/q)`` is steep (TA-SMRC: about 8 1/s on x near zero under
``bounded``) asks, from a large error, for an approach speed ``~ 8 |e|`` that the tilt limit
cannot brake: it overshoots by metres. The governor hands the law a reference
``r = p_d + o`` whose offset ``o`` starts at the vehicle's state (``o(0) = p(0) - p_d(0)``,
``do(0) = v(0) - v_d(0)``) and is driven to zero, per axis, with a bounded relative
acceleration along the time-optimal braking curve of a double integrator, made linear near
zero (the square-root controller: ``v* = -sgn(o) sqrt(2 b (|o| - b / (2 lam^2)))`` for
``|o| > b / lam^2``, ``v* = -lam o`` inside, braking at ``b = a / 2`` so that the rate loop
has the other half of the bound ``a`` to catch up with the curve; e.g. Athans & Falb, *Optimal Control*, 1966,
ch. 7, for the switching curve ``v = -sgn(x) sqrt(2 a |x|)``)::

    dd o = sat_a( kv (sat_vmax(v*(o)) - do) )
    r    = p_d + o,   dr = v_d + do,   ddr = a_d + dd o

Once ``o`` and ``do`` are zero the law sees the scenario's reference unchanged (the
governor is transparent), so tracking after the join is the paper's law on the paper's
reference. The offset is integrated exactly at the position rate (double integrator,
acceleration held), so the runner and the position node, which call the same
:class:`~hexrotor_control.laws.loops.PositionLoop`, produce the same reference.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from hexrotor_control.laws.params import ParamSpec, resolve
from hexrotor_control.laws.types import AttitudeSetpoint, PositionReference
from hexrotor_sim._jit import njit
from hexrotor_sim.scenarios.schema import CompiledScenario, Scenario


class ScenarioReference:
    """``t -> PositionReference`` from a scenario's position reference (exact derivatives)."""

    def __init__(self, compiled: CompiledScenario) -> None:
        if compiled.position is None:
            raise ValueError("scenario has no position reference")
        self._p = compiled.position
        self._yaw = compiled.yaw

    def __call__(self, t: float) -> PositionReference:
        """Reference at time ``t`` (s)."""
        p = self._p
        return PositionReference(np.array(p(t, 0)), np.array(p(t, 1)), np.array(p(t, 2)), self._yaw(t, 0)[0], self._yaw(t, 1)[0])

    def rows(self, times: Sequence[float]) -> np.ndarray:
        """The reference at each of ``times``: (n, 11) rows of position, velocity, acceleration, yaw, yaw rate, as :meth:`__call__` gives them."""
        p, y = self._p, self._yaw
        return np.array([[*p(t, 0), *p(t, 1), *p(t, 2), y(t, 0)[0], y(t, 1)[0]] for t in times], dtype=float).reshape(-1, 11)


class MinimumJerk:
    """Minimum-jerk (quintic, rest-to-rest) move from a start reference to a goal.

    Parameters
    ----------
    start : PositionReference
        Where the move begins (its position and yaw are used).
    goal : numpy.ndarray
        Target position, m.
    goal_yaw : float
        Target yaw, rad (the shorter way round).
    t0 : float
        Start time, s.
    max_speed : float
        Peak speed of the move, m/s; sets the duration (peak of a quintic is 1.875 d / T).
    """

    def __init__(self, start: PositionReference, goal: np.ndarray, goal_yaw: float, t0: float, max_speed: float = 1.0) -> None:
        self.p0 = np.array(start.position, dtype=float)
        self.d = np.asarray(goal, dtype=float) - self.p0
        self.yaw0 = start.yaw
        self.dyaw = (goal_yaw - start.yaw + math.pi) % (2 * math.pi) - math.pi
        dist = float(np.linalg.norm(self.d))
        self.duration = max(1.875 * dist / max_speed, 1.875 * abs(self.dyaw) / 1.0, 0.5)
        self.t0 = t0

    def __call__(self, t: float) -> PositionReference:
        """Reference at time ``t`` (holds the goal after the move)."""
        tt = self.duration
        s = min(max((t - self.t0) / tt, 0.0), 1.0)
        pos = 10 * s**3 - 15 * s**4 + 6 * s**5
        vel = (30 * s**2 - 60 * s**3 + 30 * s**4) / tt
        acc = (60 * s - 180 * s**2 + 120 * s**3) / tt**2
        return PositionReference(self.p0 + pos * self.d, vel * self.d, acc * self.d, self.yaw0 + pos * self.dyaw, vel * self.dyaw)


def attitude_setpoint(sc: Scenario, t: float, mass: float, gravity: float) -> AttitudeSetpoint:
    """Setpoint of an attitude-only scenario at ``t`` (thrust held as the scenario says)."""
    r, p, y = sc.compile().attitude(t, 0)
    thrust = mass * gravity
    if sc.reference.thrust == "tilt_compensated":
        thrust /= max(math.cos(r) * math.cos(p), 0.2)
    return AttitudeSetpoint(r, p, y, thrust)

PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("enabled", False, description="start the reference from the vehicle's state and join the scenario's (off: the paper)"),
    ParamSpec("slope", 2.0, 1e-3, 100.0, "1/s", "lam: slope of the join near zero offset (v* = -lam o)"),
    ParamSpec("velocity_gain", 8.0, 1e-3, 1000.0, "1/s", "kv: how fast the offset's rate follows the braking curve"),
    ParamSpec("accel_xy", 2.0, 1e-3, 100.0, "m/s^2", "largest horizontal acceleration of the offset (below the tilt limit's g tan(tilt_max))"),
    ParamSpec("accel_z", 2.0, 1e-3, 100.0, "m/s^2", "largest vertical acceleration of the offset"),
    ParamSpec("speed_max", 3.0, 1e-3, 100.0, "m/s", "largest speed of the offset relative to the scenario's reference"),
    ParamSpec("follow_on_clip", 0.0, 0.0, 1e4, "1/s", "pull of the reference towards the vehicle while the attitude calculation clips (0: at the start only)"),
)


@njit
def _governor_step(h, position, velocity, ref_p, ref_v, ref_a, offset, started, clipped, gains, out_p, out_v, out_a):  # noqa: ANN001, ANN201
    """One position period for a batch: arrays (B, 3); ``offset`` (B, 6) and ``started`` (B,) updated in place.

    ``clipped`` (B,): the attitude calculation limited the last command.
    ``gains`` = (slope, velocity_gain, accel_xy, accel_z, speed_max, follow_on_clip). Writes
    the governed reference into ``out_p``, ``out_v``, ``out_a``.
    """
    lam, kv, a_xy, a_z, v_max, follow = gains
    pull = min(1.0, follow * h)
    for b in range(position.shape[0]):
        if not started[b]:
            for i in range(3):
                offset[b, i] = position[b, i] - ref_p[b, i]
                offset[b, 3 + i] = velocity[b, i] - ref_v[b, i]
            started[b] = True
        elif clipped[b] and pull > 0.0:
            for i in range(3):
                offset[b, i] += pull * (position[b, i] - ref_p[b, i] - offset[b, i])
                offset[b, 3 + i] += pull * (velocity[b, i] - ref_v[b, i] - offset[b, 3 + i])
        for i in range(3):
            amax = a_z if i == 2 else a_xy
            o, do = offset[b, i], offset[b, 3 + i]
            brake = 0.5 * amax  # the curve brakes at half the bound: the rest lets the rate loop catch up with it
            linear = brake / (lam * lam)
            ao = abs(o)
            if ao > linear:
                target = -math.copysign(math.sqrt(2.0 * brake * (ao - 0.5 * linear)), o)
            else:
                target = -lam * o
            target = min(max(target, -v_max), v_max)
            acc = min(max(kv * (target - do), -amax), amax)
            out_p[b, i] = ref_p[b, i] + o
            out_v[b, i] = ref_v[b, i] + do
            out_a[b, i] = ref_a[b, i] + acc
            offset[b, i] = o + h * do + 0.5 * h * h * acc
            offset[b, 3 + i] = do + h * acc


class ReferenceGovernor:
    """The join from the vehicle's state to the scenario's reference (module docstring).

    Parameters
    ----------
    params : mapping, optional
        Values for :data:`PARAMS`.
    batch : int, optional
        Govern this many vehicles' references at once.
    """

    PARAMS = PARAMS

    def __init__(self, params: Mapping[str, Any] | None = None, batch: int | None = None) -> None:
        p = resolve(PARAMS, params, "governor")
        self.enabled = p["enabled"]
        self.batch = batch
        self._gains = tuple(float(p[k]) for k in ("slope", "velocity_gain", "accel_xy", "accel_z", "speed_max", "follow_on_clip"))
        self.reset()

    def reset(self) -> None:
        """Forget the vehicle's state: the next call starts the join again."""
        n = self.batch or 1
        self.offset = np.zeros((n, 6))
        self._started = np.zeros(n, dtype=bool)
        self._clipped = np.zeros(n, dtype=bool)

    def clipped(self, flag: bool | np.ndarray) -> None:
        """Tell the governor whether the attitude calculation limited the command just computed (a mask for a batch)."""
        self._clipped[:] = flag

    def __call__(self, dt: float, position: np.ndarray, velocity: np.ndarray, ref: PositionReference) -> PositionReference:
        """The reference the law tracks this period (``ref`` itself when disabled)."""
        if not self.enabled:
            return ref
        n = self.batch or 1
        arrays = (position, velocity, ref.position, ref.velocity, ref.acceleration)
        args = [np.ascontiguousarray(np.broadcast_to(np.asarray(x, dtype=float), (n, 3))) for x in arrays]
        out = [np.empty((n, 3)) for _ in range(3)]
        _governor_step(dt, *args, self.offset, self._started, self._clipped, self._gains, *out)
        if self.batch is None:
            out = [o[0] for o in out]
        return PositionReference(out[0], out[1], out[2], ref.yaw, ref.yaw_rate)
