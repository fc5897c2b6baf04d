"""Reference generators: the scenario's reference, minimum-jerk moves to a goal pose, and an attitude-only scenario's setpoint."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from hexrotor_control.laws.types import AttitudeSetpoint, PositionReference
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
