"""Second-order command filter: attitude setpoint -> (eta_d, d eta_d, dd eta_d).

The position loop sends a new attitude setpoint every 20 ms; the attitude law needs its
first and second derivatives (eq. 31). The filter is the critically damped (by default)
linear system ``x'' = wn^2 (r - x) - 2 zeta wn x'`` per axis, discretised exactly for the
attitude period with the input held (zero-order hold), so it is stable for any step.
The yaw input is unwrapped against the filter state so a +-pi crossing does not kick it.
``natural_frequency = 0`` turns the filter off: the raw setpoint with zero derivatives.

Beyond the paper, ``rate_feedforward`` (per axis, 0-1, default 0 = the filter above) feeds
the input's rate forward through the damping term, ``x'' = wn^2 (r - x) + 2 zeta wn (f r_dot - x')``
(a type-2 filter for ``f = 1``: no steady lag on a ramp, where the filter above lags by
``2 zeta / wn`` times the rate). ``r_dot`` is estimated from consecutive setpoints,
``(r_k - r_(k-1)) / T`` with ``T`` the setpoint period (:meth:`CommandFilter.new_input`; the
yaw difference wrapped), held with ``r`` until the next one. Meant for yaw, whose setpoint is
the trajectory's own (smooth) yaw: the filter's lag on it is pure error
(``docs/controllers.md``, "The command filter's lag"); roll and pitch setpoints carry the
position loop's response to odometry noise, which a rate estimate amplifies.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from hexrotor_control.laws.params import ParamSpec, resolve
from hexrotor_sim._jit import njit

_TWO_PI = 2.0 * np.pi


@njit
def _filter_step(r, rd, x, v, coef, out, rate, acc):  # noqa: ANN001, ANN201
    """One exact-ZOH step for a batch: ``x``, ``v`` (B, 3) updated in place; outputs written to out/rate/acc.

    ``r``, ``rd`` (B, 3): the held input and its fed-forward rate (``f r_dot``; zero: the plain
    filter, bit for bit). ``coef`` = (a00, a01, b0, a10, a11, b1, wn^2, 2 zeta wn, c0, c1), ``c``
    the rate input's column. Yaw (column 2) is unwrapped against the state on input and
    wrapped to [-pi, pi) on output.
    """
    a00, a01, b0, a10, a11, b1, wn2, damp = coef[0], coef[1], coef[2], coef[3], coef[4], coef[5], coef[6], coef[7]
    c0, c1 = coef[8], coef[9]
    for b in range(r.shape[0]):
        for i in range(3):
            x0, v0, ri, di = x[b, i], v[b, i], r[b, i], rd[b, i]
            if i == 2:
                ri = x0 + (ri - x0 + math.pi) % _TWO_PI - math.pi
            xn = a00 * x0 + a01 * v0 + b0 * ri + c0 * di
            vn = a10 * x0 + a11 * v0 + b1 * ri + c1 * di
            x[b, i], v[b, i] = xn, vn
            acc[b, i] = wn2 * (ri - xn) - damp * vn + damp * di
            rate[b, i] = vn
            out[b, i] = (xn + math.pi) % _TWO_PI - math.pi if i == 2 else xn


@njit
def feedforward_rate(r, last, started, f, period, rd):  # noqa: ANN001, ANN201
    """The fed-forward rate of a new input ``r`` (B, 3 or more: its first three columns) into ``rd`` (B, 3); ``last`` (B, 3) becomes ``r``.

    ``f (r - last) / period`` per axis (``f``: ``rate_feedforward``; the yaw difference wrapped
    to [-pi, pi)); zero while not ``started``.
    """
    for b in range(r.shape[0]):
        for i in range(3):
            d = 0.0
            if started:
                d = r[b, i] - last[b, i]
                if i == 2:
                    d = (d + math.pi) % _TWO_PI - math.pi
            last[b, i] = r[b, i]
            rd[b, i] = f[i] * d / period


PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("natural_frequency", 30.0, 0.0, 1e4, "rad/s", "command filter bandwidth wn (0 = off)"),
    ParamSpec("damping", 1.0, 0.1, 10.0, "", "command filter damping ratio zeta"),
    ParamSpec("acceleration_feedforward", 1.0, 0.0, 1.0, "", "fraction of the filter's dd eta_d handed to the law (1 = eq. 31's f as read)"),
    ParamSpec(
        "rate_feedforward",
        (0.0, 0.0, 0.0),
        0.0,
        1.0,
        "",
        "per axis (roll, pitch, yaw): fraction of the setpoint's rate (from consecutive setpoints) fed forward; 0 = the paper's filter, 1 = no ramp lag",
    ),
)


@lru_cache(maxsize=64)
def _zoh(dt: float, wn: float, zeta: float) -> tuple[float, ...]:
    """The exact-ZOH step's coefficients (:func:`_filter_step`'s ``coef``) for period ``dt``: one ``expm`` per filter setting, not per filter."""
    from scipy.linalg import expm  # here, not at import: scipy.linalg is a third of a runner's start-up imports

    a = np.array([[0.0, 1.0], [-(wn**2), -2 * zeta * wn]])
    b = np.array([[0.0], [wn**2]])
    m = np.zeros((3, 3))
    m[:2, :2], m[:2, 2:] = a * dt, b * dt
    e = expm(m)
    m[:2, 2:] = np.array([[0.0], [2 * zeta * wn]]) * dt  # the rate input's column, apart: the plain filter's coefficients stay as they were
    c = expm(m)[:2, 2]
    return (*(float(x) for x in e[0]), *(float(x) for x in e[1]), wn**2, 2 * zeta * wn, *(float(x) for x in c))


class CommandFilter:
    """Exact-ZOH second-order filter over three axes.

    Parameters
    ----------
    dt : float
        Update period, s.
    params : mapping, optional
        Values for :data:`PARAMS`.
    input_period : float, optional
        Period of the setpoints (s), for the ``rate_feedforward`` estimate; default ``dt``.
    """

    PARAMS = PARAMS

    def __init__(self, dt: float, params: dict | None = None, input_period: float | None = None) -> None:
        p = resolve(PARAMS, params, "command_filter")
        self.wn, self.zeta = p["natural_frequency"], p["damping"]
        self.acceleration_feedforward = p["acceleration_feedforward"]
        self.rate_feedforward = np.array(p["rate_feedforward"], dtype=float)
        self._feeds_rate = bool(self.rate_feedforward.any())
        self.input_period = dt if input_period is None else float(input_period)
        self.enabled = self.wn > 0
        self._coef = np.array(_zoh(float(dt), float(self.wn), float(self.zeta))) if self.enabled else np.zeros(10)
        self.reset(None)

    def reset(self, value: np.ndarray | None) -> None:
        """Start at rest at ``value`` (or uninitialised: the first input is taken as is)."""
        self._x = None if value is None else np.array(value, dtype=float)
        self._v = None if value is None else np.zeros_like(self._x)
        self._state_rows = None if value is None else (self._x.reshape(-1, 3), self._v.reshape(-1, 3))
        self._last = None
        self._rd = None
        self._no_rate: np.ndarray | None = None  # zeros for the kernel's rate input when nothing is fed forward (read only)

    def new_input(self, r: np.ndarray) -> None:
        """A new setpoint ``r`` arrived (once per setpoint period): update the fed-forward rate estimate.

        ``f (r - r_previous) / input_period`` per axis (the yaw difference wrapped to [-pi, pi));
        zero until the filter has started (the setpoints before its first :meth:`update`, such
        as a loop's default, are not a rate) and where ``rate_feedforward`` is 0.
        """
        if not self._feeds_rate:
            return
        r = np.array(r, dtype=float)
        started = self._x is not None and self._last is not None and self._last.shape == r.shape
        last = self._last if started else np.empty_like(r)
        self._rd = np.empty_like(r)
        feedforward_rate(r.reshape(-1, 3), last.reshape(-1, 3), started, self.rate_feedforward, self.input_period, self._rd.reshape(-1, 3))
        self._last = last

    def rows(self, r: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """:func:`_filter_step`'s inputs for input ``r``, each (n, 3): the input, the fed-forward rate, the state ``x``, ``v``.

        The state starts at rest at the first input (the rate estimate starts with the next
        setpoint), and its views are made once. Off (``natural_frequency = 0``): zeros for all
        but the input, no state. What :meth:`update` and the attitude loop's kernel
        (:func:`~hexrotor_control.laws.attitude_kernel.attitude_tick`) run on.
        """
        r = np.ascontiguousarray(r, dtype=float)  # only read (the state starts from a copy)
        if not self.enabled:
            z = np.zeros((r.size // 3, 3))
            return r.reshape(-1, 3), z, z, z
        if self._x is None:
            self._x, self._v = r.copy(), np.zeros_like(r)
            self._state_rows = (self._x.reshape(-1, 3), self._v.reshape(-1, 3))
        rd = self._rd
        if rd is None or rd.shape != r.shape:
            rd = self._no_rate
            if rd is None or rd.shape != r.shape:
                rd = self._no_rate = np.zeros_like(r)
        return (r.reshape(-1, 3), rd.reshape(-1, 3), *self._state_rows)

    def update(self, r: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Advance one period with input ``r`` (``(3,)`` or ``(B, 3)``); return value, rate and acceleration."""
        if not self.enabled:
            r = np.array(r, dtype=float)
            return r, np.zeros_like(r), np.zeros_like(r)
        rows, rd, x, v = self.rows(r)
        out, rate, acc = np.empty((3, *np.shape(r)))  # one allocation for the three outputs
        _filter_step(rows, rd, x, v, self._coef, out.reshape(-1, 3), rate.reshape(-1, 3), acc.reshape(-1, 3))
        if self.acceleration_feedforward != 1.0:
            acc *= self.acceleration_feedforward
        return out, rate, acc
