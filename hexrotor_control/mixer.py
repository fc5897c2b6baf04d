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

from hexrotor_sim._jit import njit
from hexrotor_sim.airframe import Airframe

_WEIGHTS = np.array([1e4, 1e2, 1e2, 1.0])
_TIKHONOV = 1e-1  # weight of the pull towards the pseudo-inverse solution (unknowns scaled to ~1)


@njit
def _allocate(pinv, thrust, torque, lo, hi, w2):  # noqa: ANN001, ANN201
    """Write ``w2 = pinv [T, tau]`` for a batch (thrust (B,), torque (B, 3), w2 (B, 6)); True per vehicle out of [lo, hi]."""
    nb = thrust.shape[0]
    out = np.zeros(nb, dtype=np.bool_)
    for b in range(nb):
        t, tx, ty, tz = thrust[b], torque[b, 0], torque[b, 1], torque[b, 2]
        for i in range(6):
            x = pinv[i, 0] * t + pinv[i, 1] * tx + pinv[i, 2] * ty + pinv[i, 3] * tz
            w2[b, i] = x
            if x < lo or x > hi:
                out[b] = True
    return out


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
        self._pinv = np.ascontiguousarray(np.linalg.pinv(self.m))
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
            self._pinv = np.ascontiguousarray(pinv)

    def mix(self, thrust: float, torque: np.ndarray) -> np.ndarray:
        """Rotor speeds (rad/s) for collective thrust (N) and body torque (N m)."""
        torque = np.asarray(torque, dtype=float)
        w2 = np.empty(6)
        if _allocate(self._pinv, np.array([float(thrust)]), torque.reshape(1, 3), self.w2_min, self.w2_max, w2.reshape(1, 6))[0]:
            w2, met = self._bounded_lsq(thrust, torque)
            self.saturated = not met.all()
        else:
            self.saturated = False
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
