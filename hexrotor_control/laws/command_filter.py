"""Second-order command filter: attitude setpoint -> (eta_d, d eta_d, dd eta_d).

The position loop sends a new attitude setpoint every 20 ms; the attitude law needs its
first and second derivatives (eq. 31). The filter is the critically damped (by default)
linear system ``x'' = wn^2 (r - x) - 2 zeta wn x'`` per axis, discretised exactly for the
attitude period with the input held (zero-order hold), so it is stable for any step.
The yaw input is unwrapped against the filter state so a +-pi crossing does not kick it.
``natural_frequency = 0`` turns the filter off: the raw setpoint with zero derivatives.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from scipy.linalg import expm

from hexrotor_control.laws.params import ParamSpec, resolve
from hexrotor_sim._jit import njit

_TWO_PI = 2.0 * np.pi


@njit
def _filter_step(r, x, v, coef, out, rate, acc):  # noqa: ANN001, ANN201
    """One exact-ZOH step for a batch: ``x``, ``v`` (B, 3) updated in place; outputs written to out/rate/acc.

    ``coef`` = (a00, a01, b0, a10, a11, b1, wn^2, 2 zeta wn). Yaw (column 2) is unwrapped against
    the state on input and wrapped to [-pi, pi) on output.
    """
    a00, a01, b0, a10, a11, b1, wn2, damp = coef[0], coef[1], coef[2], coef[3], coef[4], coef[5], coef[6], coef[7]
    for b in range(r.shape[0]):
        for i in range(3):
            x0, v0, ri = x[b, i], v[b, i], r[b, i]
            if i == 2:
                ri = x0 + (ri - x0 + math.pi) % _TWO_PI - math.pi
            xn = a00 * x0 + a01 * v0 + b0 * ri
            vn = a10 * x0 + a11 * v0 + b1 * ri
            x[b, i], v[b, i] = xn, vn
            acc[b, i] = wn2 * (ri - xn) - damp * vn
            rate[b, i] = vn
            out[b, i] = (xn + math.pi) % _TWO_PI - math.pi if i == 2 else xn


PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("natural_frequency", 30.0, 0.0, 1e4, "rad/s", "command filter bandwidth wn (0 = off)"),
    ParamSpec("damping", 1.0, 0.1, 10.0, "", "command filter damping ratio zeta"),
    ParamSpec("acceleration_feedforward", 1.0, 0.0, 1.0, "", "fraction of the filter's dd eta_d handed to the law (1 = eq. 31's f as read)"),
)


@lru_cache(maxsize=64)
def _zoh(dt: float, wn: float, zeta: float) -> tuple[float, ...]:
    """The exact-ZOH step's coefficients (:func:`_filter_step`'s ``coef``) for period ``dt``: one ``expm`` per filter setting, not per filter."""
    a = np.array([[0.0, 1.0], [-(wn**2), -2 * zeta * wn]])
    b = np.array([[0.0], [wn**2]])
    m = np.zeros((3, 3))
    m[:2, :2], m[:2, 2:] = a * dt, b * dt
    e = expm(m)
    return (*(float(x) for x in e[0]), *(float(x) for x in e[1]), wn**2, 2 * zeta * wn)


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
        self.acceleration_feedforward = p["acceleration_feedforward"]
        self.enabled = self.wn > 0
        if self.enabled:
            self._coef = np.array(_zoh(float(dt), float(self.wn), float(self.zeta)))
        self.reset(None)

    def reset(self, value: np.ndarray | None) -> None:
        """Start at rest at ``value`` (or uninitialised: the first input is taken as is)."""
        self._x = None if value is None else np.array(value, dtype=float)
        self._v = None if value is None else np.zeros_like(self._x)

    def update(self, r: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Advance one period with input ``r`` (``(3,)`` or ``(B, 3)``); return value, rate and acceleration."""
        r = np.array(r, dtype=float)
        if not self.enabled:
            return r, np.zeros_like(r), np.zeros_like(r)
        if self._x is None:
            self.reset(r)
        out, rate, acc = np.empty_like(r), np.empty_like(r), np.empty_like(r)
        _filter_step(r.reshape(-1, 3), self._x.reshape(-1, 3), self._v.reshape(-1, 3), self._coef, out.reshape(-1, 3), rate.reshape(-1, 3), acc.reshape(-1, 3))
        if self.acceleration_feedforward != 1.0:
            acc *= self.acceleration_feedforward
        return out, rate, acc
