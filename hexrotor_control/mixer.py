"""Control allocation: collective thrust and body torques -> six rotor speeds (eq. 37).

``w^2 = M^+ [T, tau]`` with ``M`` from :attr:`hexrotor_sim.airframe.Airframe.allocation_matrix`
(the one definition of the geometry). Rotor squared speeds are bounded to
``[w_min^2, w_max^2]``; when the request does not fit, allocation is *thrust first*: the
torque part is scaled by the largest ``alpha in [0, 1]`` for which every rotor stays in
range (attitude authority is traded before lift), and ``saturated`` is reported.

With a known rotor efficiency vector (a failed rotor has efficiency 0) and
``reallocate = True`` the pseudo-inverse is taken of ``M diag(eta)`` over the rotors that
still work, so the remaining five carry thrust and torque: the hexarotor's redundancy.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy.optimize import lsq_linear

from hexrotor_sim.airframe import Airframe

_WEIGHTS = np.array([1e4, 1e2, 1e2, 1.0])
_TIKHONOV = 1e-1  # weight of the pull towards the pseudo-inverse solution (unknowns scaled to ~1)


class Mixer:
    """Pseudo-inverse allocation with thrust-first saturation handling.

    Parameters
    ----------
    airframe : Airframe
        Nominal airframe (geometry, coefficients, rotor speed range).
    reallocate : bool
        Recompute the allocation over working rotors when efficiencies change.
    """

    def __init__(self, airframe: Airframe, reallocate: bool = True) -> None:
        self.airframe = airframe
        self.reallocate = reallocate
        self.m = airframe.allocation_matrix
        self.w2_min = airframe.rotor_speed_min**2
        self.w2_max = airframe.rotor_speed_max**2
        self.efficiency = np.ones(6)
        self._pinv = np.linalg.pinv(self.m)
        self.saturated = False

    def set_efficiency(self, efficiency: Sequence[float]) -> None:
        """Tell the mixer each rotor's thrust efficiency (0 = failed)."""
        eff = np.clip(np.asarray(efficiency, dtype=float), 0.0, 1.0)
        self.efficiency = eff
        if self.reallocate:
            working = eff > 1e-3
            mm = self.m * eff
            pinv = np.zeros((6, 4))
            pinv[working] = np.linalg.pinv(mm[:, working])
            self._pinv = pinv

    def mix(self, thrust: float, torque: np.ndarray) -> np.ndarray:
        """Rotor speeds (rad/s) for collective thrust (N) and body torque (N m)."""
        torque = np.asarray(torque, dtype=float)
        base = self._pinv[:, 0] * thrust
        rp = self._pinv[:, 1:3] @ torque[:2]
        yaw = self._pinv[:, 3] * torque[2]
        lo, hi = self.w2_min, self.w2_max
        w2 = base + rp + yaw
        self.saturated = False
        if w2.min() < lo or w2.max() > hi:
            w2, met = self._bounded_lsq(thrust, torque)
            self.saturated = not met.all()
        return np.sqrt(w2)

    def _bounded_lsq(self, thrust: float, torque: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Best squared speeds within range, and which of thrust/roll/pitch/yaw they meet.

        The redundant rotors make the bounded problem's solution set a segment or polygon;
        a small Tikhonov term towards the (unbounded) pseudo-inverse solution makes it
        strictly convex, so the answer is unique and continuous in the request (no jumps
        between equally good allocations, which would be rotor chatter).
        """
        working = self.efficiency > 1e-3
        scale = 1.0 / self.w2_max  # condition the problem: unknowns in units of w_max^2
        want = np.array([thrust, *torque])
        a = (self.m * self.efficiency)[:, working] * _WEIGHTS[:, None] / scale
        prior = (self._pinv @ want)[working] * scale
        k = int(working.sum())
        a = np.vstack([a, _TIKHONOV * np.eye(k)])
        b = np.concatenate([want * _WEIGHTS, _TIKHONOV * prior])
        res = lsq_linear(a, b, bounds=(self.w2_min * scale, 1.0), method="bvls")
        out = np.zeros(6)
        out[working] = np.clip(res.x / scale, self.w2_min, self.w2_max)
        met = np.abs((self.m * self.efficiency) @ out - want) <= 1e-6 * np.maximum(1.0, np.abs(want))
        return out, met
