"""TA-SMRC: terminal sliding-mode position control with adaptive disturbance estimate.

Paper §3.2, eqs. 16-20, as read in ``docs/controllers.md``:

* sliding surface (eq. 16)   ``S = de + c1 e + c2 phi(e)``, ``phi(e) = sig(e)^(p/q)``
* control law (eq. 19)       ``u = -a sig(S)^(p/q) - d_hat + g e3 + a_d - c1 de - c2 phi'(e) de``
* adaptive law (eq. 20 read) ``d(d_hat)/dt = k S`` (per axis; the printed ``k S^T sgn(S)``
  is a non-negative scalar and cannot track a sinusoid; the Lyapunov proof eqs. 39-42 needs
  the gradient law), with optional leakage ``-sigma d_hat`` and a bound ``|d_hat| <= d_max``.

``e = p - p_d``. ``u`` is the desired specific force (gravity compensated), m/s^2, world
frame. The term ``phi'(e) = (p/q)|e|^(p/q - 1)`` is singular at ``e = 0`` (exponent -0.4).
Non-singular treatment: for ``|e| < eps`` the power is replaced by the C1 blend
``phi(e) = l1 e + l2 e|e|`` with ``l1 = (2 - r) eps^(r-1)``, ``l2 = (r - 1) eps^(r-2)``,
``r = p/q``, which matches value and slope at ``|e| = eps``; ``phi'`` is then bounded by
``(2 - r) eps^(r-1)`` and finite everywhere, including ``e = 0``. The same blend may be
applied to the reaching term ``sig(S)^(p/q)`` (``reaching_eps``, off in the paper set).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from .params import ParamSpec, resolve
from .types import PositionReference

PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("c1", (4.0, 4.0, 5.0), 0.0, 1e3, "1/s", "linear surface gain c1 (eq. 16, Table 3)"),
    ParamSpec("c2", (4.0, 5.0, 1.0), 0.0, 1e3, "m^(1-p/q)/s", "terminal surface gain c2 (eq. 16, Table 3)"),
    ParamSpec("p", 3, 1, 99, "", "numerator of the terminal exponent p/q (Table 3)"),
    ParamSpec("q", 5, 1, 99, "", "denominator of the terminal exponent p/q, q > p (Table 3)"),
    ParamSpec("a", (6.0, 3.0, 2.0), 0.0, 1e3, "m^(1-p/q)/s^(2-p/q)", "reaching gain a (eq. 19, Table 3)"),
    ParamSpec("k", 2.0, 0.0, 1e3, "1/s", "adaptive gain k of d_hat_dot = k S (eq. 20, Table 3)"),
    ParamSpec("leakage", 0.0, 0.0, 1e3, "1/s", "sigma-modification: d_hat_dot = k S - leakage d_hat (0 = paper)"),
    ParamSpec("d_hat_max", 10.0, 0.0, 1e3, "m/s^2", "bound on each component of the disturbance estimate"),
    ParamSpec("singularity_eps", 0.01, 1e-9, 10.0, "m", "|e| below which the C1 blend replaces sig(e)^(p/q)"),
    ParamSpec("reaching_eps", 0.0, 0.0, 100.0, "m/s", "|S| below which the C1 blend replaces sig(S)^(p/q) in the reaching term (0 = paper)"),
)


def sig(x: np.ndarray, a: float) -> np.ndarray:
    """``|x|^a sgn(x)`` element-wise (0 at 0 for any a > 0)."""
    return np.sign(x) * np.abs(x) ** a


def sig_blend(x: np.ndarray, r: float, eps: float) -> tuple[np.ndarray, np.ndarray]:
    """``sig(x)^r`` and its slope, with the C1 blend ``l1 x + l2 x|x|`` for ``|x| < eps``.

    ``l1 = (2 - r) eps^(r-1)`` and ``l2 = (r - 1) eps^(r-2)`` match value and slope at
    ``|x| = eps``, so the slope is bounded by ``(2 - r) eps^(r-1)`` and finite at 0.
    ``eps = 0`` gives the plain power (slope infinite at 0, returned as inf there).
    """
    ax = np.abs(x)
    if eps <= 0.0:
        with np.errstate(divide="ignore"):
            return np.sign(x) * ax**r, r * ax ** (r - 1.0)
    l1, l2 = (2.0 - r) * eps ** (r - 1.0), (r - 1.0) * eps ** (r - 2.0)
    inner = ax < eps
    safe = np.where(inner, eps, ax)  # outer branch on a safe argument: no inf even transiently
    val = np.where(inner, l1 * x + l2 * x * ax, np.sign(x) * safe**r)
    slope = np.where(inner, l1 + 2.0 * l2 * ax, r * safe ** (r - 1.0))
    return val, slope


class TaSmrc:
    """Terminal-sliding-mode position controller with adaptive disturbance estimate.

    Parameters
    ----------
    params : mapping, optional
        Values for :data:`PARAMS` (defaults: paper Table 3).
    gravity : float
        g, m/s^2.
    """

    name = "ta_smrc"
    PARAMS = PARAMS

    def __init__(self, params: Mapping[str, Any] | None = None, gravity: float = 9.8) -> None:
        p = resolve(PARAMS, params, self.name)
        if p["p"] >= p["q"]:
            raise ValueError("parameter 'ta_smrc.p' must be smaller than 'ta_smrc.q' (0 < p/q < 1)")
        self.c1 = np.array(p["c1"])
        self.c2 = np.array(p["c2"])
        self.r = p["p"] / p["q"]
        self.a = np.array(p["a"])
        self.k = p["k"]
        self.leakage = p["leakage"]
        self.d_hat_max = p["d_hat_max"]
        self.eps = p["singularity_eps"]
        self.reaching_eps = p["reaching_eps"]
        self.g = gravity
        self.reset()

    def reset(self) -> None:
        """Zero the disturbance estimate."""
        self.disturbance_estimate = np.zeros(3)
        self.sliding_surface = np.zeros(3)
        self._frozen = False

    def terminal(self, e: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``phi(e)`` and ``phi'(e)`` with the non-singular blend below ``eps``."""
        return sig_blend(e, self.r, self.eps)

    def freeze_adaptation(self, frozen: bool) -> None:
        """Pause d_hat adaptation (anti-windup while the commanded force is being limited)."""
        self._frozen = frozen

    def update(self, dt: float, position: np.ndarray, velocity: np.ndarray, ref: PositionReference) -> np.ndarray:
        """Desired specific force ``u`` (m/s^2, world, gravity compensated), eq. 19."""
        e = position - ref.position
        de = velocity - ref.velocity
        phi, dphi = self.terminal(e)
        s = de + self.c1 * e + self.c2 * phi
        self.sliding_surface = s
        reach = sig_blend(s, self.r, self.reaching_eps)[0] if self.reaching_eps > 0 else sig(s, self.r)
        u = -self.a * reach - self.disturbance_estimate + ref.acceleration - self.c1 * de - self.c2 * dphi * de
        u[2] += self.g
        if not self._frozen:
            d = self.disturbance_estimate + dt * (self.k * s - self.leakage * self.disturbance_estimate)
            self.disturbance_estimate = np.clip(d, -self.d_hat_max, self.d_hat_max)
        return u

    def debug(self) -> dict[str, np.ndarray]:
        """Internals for analysis: sliding surface S and estimate d_hat."""
        return {"sliding_surface": self.sliding_surface.copy(), "disturbance_estimate": self.disturbance_estimate.copy()}
