"""Dryden turbulence (MIL-F-8785C low-altitude model): a seeded gust velocity added to the wind.

The three gust components (longitudinal ``u`` along the mean wind's heading, lateral ``v``,
vertical ``w`` up) are Gaussian processes with the Dryden power spectral densities in
temporal frequency (rad/s, one-sided, each integrating to its sigma squared)::

    Phi_u(om) = sigma_u^2 2 L_u / (pi V) / (1 + (L_u om / V)^2)
    Phi_v(om) = sigma_v^2 L_v / (pi V) (1 + 3 (L_v om / V)^2) / (1 + (L_v om / V)^2)^2   (w alike)

(Taylor's frozen field flown through at the airspeed ``V``). Each is the output of its
shaping filter (first order for ``u``, second order with a zero for ``v`` and ``w``), sampled
exactly on the plant's half-step grid: the filter's state is advanced by its exact
discretisation (transition ``expm(A h)`` and the covariance it adds, from the stationary
one) and starts in its stationary distribution, so the series has the analytic spectrum from
t = 0 with no transient. The recursion is a scalar numba loop over blocks, computed once per
run ahead of the plant; the plant's hot path only reads it.
"""

from __future__ import annotations

import math

import numpy as np

from hexrotor_sim._jit import njit

FT = 0.3048  # m
#: wind speed at 20 ft (m/s) of the named intensities: 15, 30, 45 knots (MIL-F-8785C, MIL-HDBK-1797)
W20 = {"light": 15 * 0.514444, "moderate": 30 * 0.514444, "severe": 45 * 0.514444}


def low_altitude(w20: float, altitude: float) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """Sigmas (m/s) and length scales (m) of u, v, w at ``altitude`` (m, below 1000 ft) for the wind speed ``w20`` (m/s) at 20 ft.

    MIL-F-8785C: ``L_w = h``, ``L_u = L_v = h / (0.177 + 0.000823 h)^1.2`` and
    ``sigma_w = 0.1 W20``, ``sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4``, h in ft.
    """
    h = max(altitude / FT, 10.0)  # the model is given from 10 ft up
    k = 0.177 + 0.000823 * h
    sw = 0.1 * w20
    su = sw / k**0.4
    lu = h / k**1.2 * FT
    return (su, su, sw), (lu, lu, h * FT)


def psd(omega: np.ndarray, sigma: float, length: float, airspeed: float, component: str) -> np.ndarray:
    """The analytic one-sided Dryden PSD of one component, (m/s)^2 per rad/s, at ``omega`` (rad/s)."""
    x = (length * np.asarray(omega, dtype=float) / airspeed) ** 2
    if component == "u":
        return sigma**2 * 2.0 * length / (math.pi * airspeed) / (1.0 + x)
    return sigma**2 * length / (math.pi * airspeed) * (1.0 + 3.0 * x) / (1.0 + x) ** 2


def _chol2(m: np.ndarray) -> np.ndarray:
    """Lower Cholesky factor of a 2x2 positive semi-definite matrix (a zero pivot gives a zero column)."""
    l00 = math.sqrt(max(m[0, 0], 0.0))
    l10 = m[1, 0] / l00 if l00 > 0 else 0.0
    return np.array([[l00, 0.0], [l10, math.sqrt(max(m[1, 1] - l10 * l10, 0.0))]])


def _moments(c: float, h: float) -> tuple[float, float, float]:
    """``I_n = integral_0^h s^n exp(-c s) ds`` for n = 0, 1, 2 (``h = inf``: the stationary ones); a series where ``c h`` is small."""
    if math.isinf(h):
        return 1.0 / c, 1.0 / c**2, 2.0 / c**3
    x = c * h
    if x < 0.1:  # the closed forms cancel: sum (-c)^k h^(k+n+1) / (k! (k+n+1))
        terms = [(-x) ** k / math.factorial(k) for k in range(14)]
        return tuple(h ** (n + 1) * sum(t / (k + n + 1) for k, t in enumerate(terms)) for n in range(3))
    e = math.exp(-x)
    return (1.0 - e) / c, (1.0 - e * (1.0 + x)) / c**2, (2.0 - e * (2.0 + 2.0 * x + x * x)) / c**3


def _discretise(sigma: float, length: float, airspeed: float, h: float, second_order: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(transition, Cholesky of the covariance one step adds, output row, Cholesky of the stationary covariance) of one shaping filter at step ``h``.

    In closed form: the filters' poles are real (``-1/tau``, double for ``v`` and ``w``), so
    ``exp(A s) B`` is ``exp(-s/tau)`` times a polynomial in ``s`` and the covariances are
    integrals of ``s^n exp(-2 s / tau)``.
    """
    tau = length / airspeed
    c2 = 2.0 / tau
    if second_order:  # (1 + sqrt(3) tau s) / (1 + tau s)^2, controllable canonical form, B = [0, 1]
        e = math.exp(-h / tau)
        ad = e * np.array([[1.0 + h / tau, h], [-h / tau**2, 1.0 - h / tau]])
        c = np.array([1.0 / tau**2, math.sqrt(3.0) / tau])

        def cov(i0: float, i1: float, i2: float) -> np.ndarray:  # exp(A s) B = exp(-s/tau) [s, 1 - s/tau]
            off = i1 - i2 / tau
            return np.array([[i2, off], [off, i0 - 2.0 * i1 / tau + i2 / tau**2]])

        p, q = cov(*_moments(c2, math.inf)), cov(*_moments(c2, h))
    else:  # 1 / (1 + tau s); the second state is idle
        ad = np.array([[math.exp(-h / tau), 0.0], [0.0, 0.0]])
        c = np.array([1.0 / tau, 0.0])
        p = np.array([[tau / 2.0, 0.0], [0.0, 0.0]])
        q = np.array([[-tau / 2.0 * math.expm1(-2.0 * h / tau), 0.0], [0.0, 0.0]])
    scale = sigma / math.sqrt(float(c @ p @ c))  # the output's variance is sigma^2
    return ad, _chol2(q), c * scale, _chol2(p)


@njit
def _run(ad, lq, c, x, z, out):  # noqa: ANN001, ANN201
    """Advance the three filters over ``z`` (n, 6) normals: ``out[k, n]`` the gust at the n-th point, ``x`` (3, 2) carried."""
    for n in range(z.shape[0]):
        for k in range(3):
            out[k, n] = c[k, 0] * x[k, 0] + c[k, 1] * x[k, 1]
            z0, z1 = z[n, 2 * k], z[n, 2 * k + 1]
            x0 = ad[k, 0, 0] * x[k, 0] + ad[k, 0, 1] * x[k, 1] + lq[k, 0, 0] * z0
            x1 = ad[k, 1, 0] * x[k, 0] + ad[k, 1, 1] * x[k, 1] + lq[k, 1, 0] * z0 + lq[k, 1, 1] * z1
            x[k, 0], x[k, 1] = x0, x1


class DrydenTurbulence:
    """The gust velocity (m/s, world) of one run on the grid ``j h`` (``h`` the plant's half step), generated ahead in blocks.

    Parameters
    ----------
    sigma, length : tuple of 3 floats
        Standard deviations (m/s) and length scales (m) of ``u, v, w``.
    airspeed : float
        Speed through the frozen field, m/s.
    heading : float
        Direction of ``u`` in the horizontal plane, rad from the world x axis.
    seed : int
        The normals' generator seed (``numpy.random.default_rng``).
    h : float
        Grid step, s.
    """

    def __init__(self, sigma, length, airspeed: float, heading: float, seed: int, h: float, block: int = 8192) -> None:  # noqa: ANN001
        parts = [_discretise(s, L, airspeed, h, k > 0) for k, (s, L) in enumerate(zip(sigma, length))]
        self._ad, self._lq, self._c, self._p0 = (np.ascontiguousarray(np.array([p[i] for p in parts])) for i in range(4))
        ch, sh = math.cos(heading), math.sin(heading)
        self._rot = np.array([[ch, -sh, 0.0], [sh, ch, 0.0], [0.0, 0.0, 1.0]])  # (u, v, w) -> world
        self.seed, self.block = seed, block
        self._restart()

    def _restart(self) -> None:
        self._rng = np.random.default_rng(self.seed)
        z = self._rng.standard_normal((3, 2))
        self._x = np.einsum("kij,kj->ki", self._p0, z)  # stationary from the start
        self._start, self._buf = 0, np.zeros((3, 0))

    def values(self, start: int, n: int) -> np.ndarray:
        """Gust velocity (3, n), world frame, at the grid points ``start .. start+n-1``."""
        if start < self._start:
            self._restart()
        end = self._start + self._buf.shape[1]
        if start + n > end:
            m = max(start + n - end, self.block)
            new = np.empty((3, m))
            _run(self._ad, self._lq, self._c, self._x, self._rng.standard_normal((m, 6)), new)
            keep = self._buf[:, max(start - self._start, 0) :]
            self._start = self._start + self._buf.shape[1] - keep.shape[1]
            self._buf = np.concatenate([keep, self._rot @ new], axis=1)
        return self._buf[:, start - self._start : start - self._start + n]
