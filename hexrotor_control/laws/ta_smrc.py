"""TA-SMRC: terminal sliding-mode position control with adaptive disturbance estimate.

Paper §3.2, eqs. 16-20, as read in ``docs/controllers.md``:

* sliding surface (eq. 16)   ``S = de + c1 e + c2 phi(e)``, ``phi(e) = sig(e)^(p/q)``
* control law (eq. 19)       ``u = -a sig(S)^(p/q) - d_hat + g e3 + a_d - c1 de - c2 phi'(e) de``
* adaptive law (eq. 20 read) ``d(d_hat)/dt = k S`` (per axis; the printed ``k S^T sgn(S)``
  is a non-negative scalar and cannot track a sinusoid; the Lyapunov proof eqs. 39-42 needs
  the gradient law), with optional leakage ``-sigma d_hat`` and a bound ``|d_hat| <= d_max``.
  ``adaptation: sign`` is the other reading of eq. 20, ``d(d_hat)/dt = k sgn(S)`` per axis
  (the sentence before it: "a sign function of the sliding surface is introduced").

``e = p - p_d``. ``u`` is the desired specific force (gravity compensated), m/s^2, world
frame. The term ``phi'(e) = (p/q)|e|^(p/q - 1)`` is singular at ``e = 0`` (exponent -0.4).
Non-singular treatment: for ``|e| < eps`` the power is replaced by the C1 blend
``phi(e) = l1 e + l2 e|e|`` with ``l1 = (2 - r) eps^(r-1)``, ``l2 = (r - 1) eps^(r-2)``,
``r = p/q``, which matches value and slope at ``|e| = eps``; ``phi'`` is then bounded by
``(2 - r) eps^(r-1)`` and finite everywhere, including ``e = 0``. The same blend may be
applied to the reaching term ``sig(S)^(p/q)`` (``reaching_eps``, off in the paper set).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from hexrotor_control.laws.params import ParamSpec, resolve
from hexrotor_control.laws.types import PositionReference
from hexrotor_sim._jit import njit

#: eq. 20's readings, by their code in the kernel's gains (0, 1)
ADAPTATION_LAWS = ("gradient", "sign")

PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("c1", (4.0, 4.0, 5.0), 0.0, 1e3, "1/s", "linear surface gain c1 (eq. 16, Table 3)"),
    ParamSpec("c2", (4.0, 5.0, 1.0), 0.0, 1e3, "m^(1-p/q)/s", "terminal surface gain c2 (eq. 16, Table 3)"),
    ParamSpec("p", 3, 1, 99, "", "numerator of the terminal exponent p/q (Table 3)"),
    ParamSpec("q", 5, 1, 99, "", "denominator of the terminal exponent p/q, q > p (Table 3)"),
    ParamSpec("a", (6.0, 3.0, 2.0), 0.0, 1e3, "m^(1-p/q)/s^(2-p/q)", "reaching gain a (eq. 19, Table 3)"),
    ParamSpec("k", 2.0, 0.0, 1e3, "1/s", "adaptive gain k of d_hat_dot = k S (eq. 20, Table 3; m/s^3 with adaptation 'sign')"),
    ParamSpec(
        "adaptation",
        "gradient",
        description="eq. 20's law: 'gradient' d_hat_dot = k S (our reading), 'sign' d_hat_dot = k sgn(S) per axis",
        choices=ADAPTATION_LAWS,
    ),
    ParamSpec("leakage", 0.0, 0.0, 1e3, "1/s", "sigma-modification: d_hat_dot = k S - leakage d_hat (0 = paper)"),
    ParamSpec("d_hat_max", 10.0, 0.0, 1e3, "m/s^2", "bound on each component of the disturbance estimate"),
    ParamSpec("singularity_eps", 0.01, 1e-9, 10.0, "m", "|e| below which the C1 blend replaces sig(e)^(p/q)"),
    ParamSpec("reaching_eps", 0.0, 0.0, 100.0, "m/s", "|S| below which the C1 blend replaces sig(S)^(p/q) in the reaching term (0 = paper)"),
)


@njit
def sig_blend_scalar(x: float, r: float, eps: float) -> tuple[float, float]:
    """``sig(x)^r`` and its slope, with the C1 blend ``l1 x + l2 x|x|`` for ``|x| < eps``.

    ``l1 = (2 - r) eps^(r-1)`` and ``l2 = (r - 1) eps^(r-2)`` match value and slope at
    ``|x| = eps``, so the slope is bounded by ``(2 - r) eps^(r-1)`` and finite at 0.
    ``eps = 0`` gives the plain power (slope infinite at 0, returned as inf there).
    """
    ax = abs(x)
    sg = 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)
    if eps <= 0.0:
        return sg * ax**r, (r * ax ** (r - 1.0) if ax > 0.0 else math.inf)
    if ax < eps:
        l1, l2 = (2.0 - r) * eps ** (r - 1.0), (r - 1.0) * eps ** (r - 2.0)
        return l1 * x + l2 * x * ax, l1 + 2.0 * l2 * ax
    return sg * ax**r, r * ax ** (r - 1.0)


def sig_blend(x: np.ndarray, r: float, eps: float) -> tuple[np.ndarray, np.ndarray]:
    """:func:`sig_blend_scalar` element-wise over an array."""
    x = np.asarray(x, dtype=float)
    pairs = [sig_blend_scalar(float(v), r, eps) for v in x.ravel()]
    val, slope = (np.array([p[i] for p in pairs]).reshape(x.shape) for i in (0, 1))
    return val, slope


@njit
def _ta_smrc_step(dt, position, velocity, ref_p, ref_v, ref_a, c1, c2, a, d_hat, frozen, gains):  # noqa: ANN001, ANN201
    """Eqs. 16, 19, 20 for a batch: arrays (B, 3), ``frozen`` (B,); ``d_hat`` updated in place.

    ``gains`` = (r, eps, reaching_eps, k, leakage, d_hat_max, g, sign): ``sign`` non-zero
    adapts with ``k sgn(S)`` instead of ``k S``. Returns ``u`` and ``S``, (B, 3) each.
    """
    r, eps, reaching_eps, k, leakage, d_max, g, sign = gains
    nb = position.shape[0]
    u = np.empty((nb, 3))
    surface = np.empty((nb, 3))
    for b in range(nb):
        for i in range(3):
            e = position[b, i] - ref_p[b, i]
            de = velocity[b, i] - ref_v[b, i]
            phi, dphi = sig_blend_scalar(e, r, eps)
            s = de + c1[i] * e + c2[i] * phi
            surface[b, i] = s
            reach = sig_blend_scalar(s, r, reaching_eps)[0]
            dh = d_hat[b, i]
            u[b, i] = -a[i] * reach - dh + ref_a[b, i] - c1[i] * de - c2[i] * dphi * de + (g if i == 2 else 0.0)
            if not frozen[b]:
                drive = (1.0 if s > 0.0 else (-1.0 if s < 0.0 else 0.0)) if sign != 0.0 else s
                d = dh + dt * (k * drive - leakage * dh)
                d_hat[b, i] = min(max(d, -d_max), d_max)
    return u, surface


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

    def __init__(self, params: Mapping[str, Any] | None = None, gravity: float = 9.8, batch: int | None = None) -> None:
        p = resolve(PARAMS, params, self.name)
        self.batch = batch
        if p["p"] >= p["q"]:
            raise ValueError("parameter 'ta_smrc.p' must be smaller than 'ta_smrc.q' (0 < p/q < 1)")
        self.c1 = np.array(p["c1"], dtype=float)
        self.c2 = np.array(p["c2"], dtype=float)
        self.r = p["p"] / p["q"]
        self.a = np.array(p["a"], dtype=float)
        self.k = p["k"]
        self.leakage = p["leakage"]
        self.d_hat_max = p["d_hat_max"]
        self.eps = p["singularity_eps"]
        self.reaching_eps = p["reaching_eps"]
        self.adaptation = p["adaptation"]
        self.g = gravity
        sign = float(ADAPTATION_LAWS.index(self.adaptation))
        self._gains = (self.r, self.eps, self.reaching_eps, float(self.k), float(self.leakage), float(self.d_hat_max), float(gravity), sign)
        self.reset()

    def reset(self) -> None:
        """Zero the disturbance estimate."""
        shape = (3,) if self.batch is None else (self.batch, 3)
        self.disturbance_estimate = np.zeros(shape)
        self.sliding_surface = np.zeros(shape)
        self._frozen = np.zeros(1 if self.batch is None else self.batch, dtype=bool)

    def terminal(self, e: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``phi(e)`` and ``phi'(e)`` with the non-singular blend below ``eps``."""
        return sig_blend(e, self.r, self.eps)

    def freeze_adaptation(self, frozen: bool | np.ndarray) -> None:
        """Pause d_hat adaptation (anti-windup while the commanded force is being limited); a mask for a batch."""
        self._frozen[:] = frozen

    def update(self, dt: float, position: np.ndarray, velocity: np.ndarray, ref: PositionReference) -> np.ndarray:
        """Desired specific force ``u`` (m/s^2, world, gravity compensated), eq. 19.

        Arrays (and the reference's) are ``(3,)``, or ``(B, 3)`` for a batch of vehicles.
        """
        args = (np.asarray(x, dtype=float).reshape(-1, 3) for x in (position, velocity, ref.position, ref.velocity, ref.acceleration))
        u, s = _ta_smrc_step(dt, *args, self.c1, self.c2, self.a, self.disturbance_estimate.reshape(-1, 3), self._frozen, self._gains)
        if self.batch is None:
            u, s = u[0], s[0]
        self.sliding_surface = s
        return u

    def debug(self) -> dict[str, np.ndarray]:
        """Internals for analysis: sliding surface S and estimate d_hat."""
        return {"sliding_surface": self.sliding_surface.copy(), "disturbance_estimate": self.disturbance_estimate.copy()}
