"""GA-STSMC: gain-adaptive super-twisting sliding-mode attitude control (§3.4, eqs. 29-36).

As read in ``docs/controllers.md``, with ``e = eta - eta_d`` (yaw error wrapped) and the
paper's simplification ``d(eta)/dt = omega`` (R ~ I; the plant does not simplify)::

    s   = c3 e + de                                                  (eq. 33)
    tau = I (-c3 de - f - k1 sig(s)^(1/2) - k2 z),  z = int sgn(s) dt  (eq. 35)
    f   = -I^-1 (omega x I omega) - eta_dd_d                         (eq. 31, R ~ I)
    dk1/dt = gamma1 if |s| > delta else 0                            (eq. 36, read)
    dk2/dt = gamma2 |s|,   k2 > k1^2 / 4 kept                        (eq. 36)

Gains are per axis. ``integral_form = "paper"`` multiplies the running integral by the
current k2 (as printed); ``"standard"`` integrates ``k2 sgn(s)`` (the usual adaptive
super-twisting form, which does not rescale the stored disturbance compensation when k2
changes). Adaptive gains are clamped to ``k1_max``/``k2_max`` and frozen, together with
the integral, while the mixer reports saturated rotors (anti-windup).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from .params import ParamSpec, resolve
from .ta_smrc import sig

PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("c3", (5.0, 5.0, 7.0), 0.0, 1e4, "1/s", "sliding surface gain c3 (eq. 33, Table 3)"),
    ParamSpec("k1_init", 2.0, 0.0, 1e4, "rad^(1/2)/s^(3/2)", "initial k1 (Table 3)"),
    ParamSpec("k2_init", 5.0, 0.0, 1e6, "rad/s^2", "initial k2 (Table 3)"),
    ParamSpec("gamma1", 4.0, 0.0, 1e4, "1/s", "k1 adaptation rate gamma1 (eq. 36, Table 3)"),
    ParamSpec("gamma2", 6.0, 0.0, 1e6, "1/s", "k2 adaptation rate gamma2 (eq. 36, Table 3)"),
    ParamSpec("delta", 0.01, 0.0, 10.0, "rad/s", "dead band on |s| below which k1 stops growing (not in the paper)"),
    ParamSpec("k1_max", 1e3, 0.0, 1e6, "", "upper clamp on k1"),
    ParamSpec("k2_max", 1e6, 0.0, 1e9, "", "upper clamp on k2"),
    ParamSpec("k2_margin", 1.05, 1.0, 100.0, "", "k2 is kept >= k2_margin * k1^2 / 4"),
    ParamSpec("integral_form", "paper", unit="", description="'paper': k2(t) * int sgn(s); 'standard': int k2 sgn(s)", choices=("paper", "standard")),
)


def attitude_error(eta: np.ndarray, eta_d: np.ndarray) -> np.ndarray:
    """``eta - eta_d`` with every component wrapped to [-pi, pi)."""
    return (eta - eta_d + np.pi) % (2.0 * np.pi) - np.pi


class GaStsmc:
    """Gain-adaptive super-twisting attitude controller.

    Parameters
    ----------
    params : mapping, optional
        Values for :data:`PARAMS` (defaults: paper Table 3).
    inertia : sequence of float
        Nominal principal inertia used by the law, kg m^2.
    """

    name = "ga_stsmc"
    PARAMS = PARAMS

    def __init__(self, params: Mapping[str, Any] | None = None, inertia: Sequence[float] = (0.035, 0.035, 0.06)) -> None:
        p = resolve(PARAMS, params, self.name)
        self.c3 = np.array(p["c3"])
        self.gamma1, self.gamma2, self.delta = p["gamma1"], p["gamma2"], p["delta"]
        self.k1_max, self.k2_max, self.k2_margin = p["k1_max"], p["k2_max"], p["k2_margin"]
        self.standard_integral = p["integral_form"] == "standard"
        self._k_init = (p["k1_init"], p["k2_init"])
        if p["k2_init"] <= p["k1_init"] ** 2 / 4:
            raise ValueError("parameters 'ga_stsmc.k2_init' must exceed k1_init^2/4")
        self.inertia = np.asarray(inertia, dtype=float)
        self.reset()

    def reset(self) -> None:
        """Gains back to their initial values, integral to zero."""
        self.k1 = np.full(3, self._k_init[0])
        self.k2 = np.full(3, self._k_init[1])
        self.integral = np.zeros(3)
        self.sliding_surface = np.zeros(3)
        self._frozen = False

    def freeze_adaptation(self, frozen: bool) -> None:
        """Pause gain adaptation and the integral (rotors saturated)."""
        self._frozen = frozen

    def update(
        self,
        dt: float,
        eta: np.ndarray,
        omega: np.ndarray,
        eta_d: np.ndarray,
        eta_d_dot: np.ndarray,
        eta_d_ddot: np.ndarray,
    ) -> np.ndarray:
        """Body torque (N m), eq. 35."""
        e = attitude_error(eta, eta_d)
        de = omega - eta_d_dot
        s = self.c3 * e + de
        self.sliding_surface = s
        sg = np.sign(s)
        integral_term = self.integral if self.standard_integral else self.k2 * self.integral
        iw = self.inertia * omega
        gyro = np.cross(omega, iw)
        tau = self.inertia * (-self.c3 * de + eta_d_ddot - self.k1 * sig(s, 0.5) - integral_term) + gyro
        if not self._frozen:
            self.integral = self.integral + dt * (self.k2 * sg if self.standard_integral else sg)
            abs_s = np.abs(s)
            k1 = np.where(abs_s > self.delta, self.k1 + self.gamma1 * dt, self.k1)
            self.k1 = np.minimum(k1, self.k1_max)
            k2 = np.maximum(self.k2 + self.gamma2 * abs_s * dt, self.k2_margin * self.k1**2 / 4.0)
            self.k2 = np.minimum(k2, self.k2_max)
        return tau

    def debug(self) -> dict[str, np.ndarray]:
        """Internals for analysis: s, k1, k2."""
        return {"sliding_surface": self.sliding_surface.copy(), "k1": self.k1.copy(), "k2": self.k2.copy()}
