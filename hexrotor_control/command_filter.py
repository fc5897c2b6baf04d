"""Second-order command filter: attitude setpoint -> (eta_d, d eta_d, dd eta_d).

The position loop sends a new attitude setpoint every 20 ms; the attitude law needs its
first and second derivatives (eq. 31). The filter is the critically damped (by default)
linear system ``x'' = wn^2 (r - x) - 2 zeta wn x'`` per axis, discretised exactly for the
attitude period with the input held (zero-order hold), so it is stable for any step.
The yaw input is unwrapped against the filter state so a +-pi crossing does not kick it.
``natural_frequency = 0`` turns the filter off: the raw setpoint with zero derivatives.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import expm

from .params import ParamSpec, resolve

PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("natural_frequency", 30.0, 0.0, 1e4, "rad/s", "command filter bandwidth wn (0 = off)"),
    ParamSpec("damping", 1.0, 0.1, 10.0, "", "command filter damping ratio zeta"),
)


class CommandFilter:
    """Exact-ZOH second-order filter over three axes.

    Parameters
    ----------
    dt : float
        Update period, s.
    params : mapping, optional
        Values for :data:`PARAMS`.
    """

    PARAMS = PARAMS

    def __init__(self, dt: float, params: dict | None = None) -> None:
        p = resolve(PARAMS, params, "command_filter")
        self.wn, self.zeta = p["natural_frequency"], p["damping"]
        self.enabled = self.wn > 0
        if self.enabled:
            a = np.array([[0.0, 1.0], [-(self.wn**2), -2 * self.zeta * self.wn]])
            b = np.array([[0.0], [self.wn**2]])
            m = np.zeros((3, 3))
            m[:2, :2], m[:2, 2:] = a * dt, b * dt
            e = expm(m)
            self._ad, self._bd = e[:2, :2], e[:2, 2]
        self.reset(None)

    def reset(self, value: np.ndarray | None) -> None:
        """Start at rest at ``value`` (or uninitialised: the first input is taken as is)."""
        self._x = None if value is None else np.array(value, dtype=float)
        self._v = np.zeros(3)

    def update(self, r: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Advance one period with input ``r``; return value, rate and acceleration."""
        r = np.asarray(r, dtype=float)
        if not self.enabled:
            return r.copy(), np.zeros(3), np.zeros(3)
        if self._x is None:
            self.reset(r)
        r = r.copy()
        r[2] = self._x[2] + (r[2] - self._x[2] + np.pi) % (2 * np.pi) - np.pi
        x = self._ad[0, 0] * self._x + self._ad[0, 1] * self._v + self._bd[0] * r
        v = self._ad[1, 0] * self._x + self._ad[1, 1] * self._v + self._bd[1] * r
        self._x, self._v = x, v
        acc = self.wn**2 * (r - x) - 2 * self.zeta * self.wn * v
        out = x.copy()
        out[2] = (out[2] + np.pi) % (2 * np.pi) - np.pi
        return out, v.copy(), acc
