"""GA-STSMC: gain-adaptive super-twisting sliding-mode attitude control (§3.4, eqs. 29-36).

As read in ``docs/controllers.md``, with ``e = eta - eta_d`` (yaw error wrapped) and ``R(eta)``
the Euler-rate matrix of eq. 6 (``d(eta)/dt = R omega``)::

    de  = R omega - eta_d_dot                                        (eq. 30)
    s   = c3 e + de                                                  (eq. 33)
    f   = Rdot omega - R I^-1 (omega x I omega) - eta_dd_d,  g = R I^-1  (eq. 31)
    tau = g^-1 (-c3 de - f - k1 sig(s)^(1/2) - z),  z = k2 int sgn(s) dt  (eq. 35)
        = I R^-1 (eta_dd_d - Rdot omega - c3 de - k1 sig(s)^(1/2) - z) + omega x I omega
    dk1/dt = gamma1 if |s| > delta else 0                            (eq. 36, read; k1_switch "e": |e| as printed)
    dk2/dt = gamma2 |s|,   k2 > k1^2 / 4 kept                        (eq. 36)

``R^-1`` has no singularity; ``R`` and ``Rdot`` divide by ``cos(theta)``, kept at least
:data:`COS_PITCH_MIN` in magnitude, its sign kept: within 0.6 deg of theta = +-90 deg the
torque stays finite (large; the mixer bounds it). The tilt limit keeps flight far from there.
``kinematics = "body_rates"`` is the simplification R ~ I (the body rates stand for the Euler
rates, ``Rdot omega = 0``, ``R^-1 = I``): a reading to compare, not the law as printed.

Gains are per axis (``adaptive_gains = "per_axis"``, on ``|s_i|``); ``"scalar"`` is the
proof's form (eqs. 54-56): one ``k1``, ``k2`` adapted on ``||s||`` (the switch on ``||e||``,
the dead band on the norm of the per-axis noise estimates) and the term
``k1 ||s||^(1/2) sgn(s)``; the integral stays per axis. ``integral_form = "paper"`` multiplies the running integral by the
current k2 (as printed); ``"standard"`` integrates ``k2 sgn(s)`` (the usual adaptive
super-twisting form, which does not rescale the stored disturbance compensation when k2
changes). Adaptive gains are clamped to ``k1_max``/``k2_max`` and frozen, together with
the integral, while the mixer reports saturated rotors (anti-windup).

Gain law (``adaptation``), beyond the paper and selectable; ``paper`` is eq. 36 as read:

* ``paper``: monotone, ``dk1/dt = gamma1`` while ``|s| > mu``, ``dk2/dt = gamma2 |s|``.
  It cannot decrease, so noise or a sampling ripple that keeps ``|s|`` above the dead band
  makes the gains grow without end (``docs/controllers.md``).
* ``shtessel2012``: the adaptive-gain super-twisting law of Shtessel, Taleb & Plestan,
  "A novel adaptive-gain supertwisting sliding mode controller: methodology and
  application", Automatica 48(5):759-769, 2012 (their ``alpha``, ``beta`` adaptation in its
  usually cited form; the paper's own text was not at hand here, only its abstract)::

      dk1/dt = omega1 sqrt(gamma1/2) sgn(|s| - mu)   if k1 > k1_min     (``shtessel_rate``)
             = eta                                    if k1 <= k1_min    (``shtessel_eta``)
      k2     = 2 epsilon k1                                              (``shtessel_epsilon``)

  so ``k1`` rises while the sliding variable is outside the dead band and *falls* once it is
  inside: the gains settle where ``|s|`` sits around ``mu`` instead of growing. A ``k1_init``
  below ``k1_min`` starts at ``k1_min`` (``k2`` raised to match) instead of climbing at ``eta``. Their
  super-twisting integral is ``dv/dt = -beta sgn(s)``, the ``standard`` integral form here
  (required: the ``paper`` form would rescale the stored disturbance estimate each time
  ``k2`` falls). ``k2 >= k2_margin k1^2 / 4`` is kept as with the paper law.

Dead band ``mu``, both laws: ``mu = delta + noise_gain * sigma_s``. ``delta`` is a fixed
floor (the paper's delta, rad/s); ``sigma_s`` is an online estimate, per axis, of the part
of the sliding variable that the loop cannot remove: measurement noise and the
discrete-time ripple of the sampled super-twisting loop. It is the RMS of the sample-to-
sample increment of ``s`` over ``noise_window`` seconds, divided by sqrt(2)
(``sigma_s^2 = EWMA((s_k - s_(k-1))^2) / 2``): for white noise of standard deviation sigma
on ``s`` that is sigma; a smooth ``s`` (the real sliding motion, or a reaching phase with
bounded ``ds/dt``) adds only ``(h ds/dt)^2 / 2``, which is the O(h) accuracy of the sampled
loop. ``noise_gain = 0`` (the paper set) turns the estimate off.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from hexrotor_control.laws.params import ParamSpec, resolve
from hexrotor_sim._jit import njit

#: ``|cos(theta)|`` is kept at least this in ``R(eta)`` and its derivative: finite at theta = +-90 deg
COS_PITCH_MIN = 0.01

#: the laws' attitude kinematics (GA-STSMC and both attitude baselines)
KINEMATICS = ParamSpec(
    "kinematics",
    "euler_rates",
    description="'euler_rates': R(eta) of eq. 6 and its derivative in the law (eqs. 30-35 as printed); 'body_rates': R ~ I, body rates for Euler rates",
    choices=("euler_rates", "body_rates"),
)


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
    ParamSpec(
        "adaptation",
        "paper",
        description="gain law: 'paper' = eq. 36 as read (monotone); 'shtessel2012' = Shtessel, Taleb & Plestan 2012 (k1 falls inside the dead band)",
        choices=("paper", "shtessel2012"),
    ),
    ParamSpec("shtessel_rate", 4.0, 0.0, 1e4, "rad^(1/2)/s^(5/2)", "shtessel2012: |dk1/dt| = omega1 sqrt(gamma1/2) outside/inside the dead band"),
    ParamSpec("shtessel_epsilon", 1.25, 1e-3, 1e3, "rad^(1/2)/s^(1/2)", "shtessel2012: k2 = 2 epsilon k1 (1.25 gives Table 3's k2/k1 = 5/2)"),
    ParamSpec("k1_min", 2.0, 0.0, 1e4, "rad^(1/2)/s^(3/2)", "shtessel2012: alpha_m, k1 does not stay below it (default: Table 3's k1(0))"),
    ParamSpec("shtessel_eta", 0.5, 0.0, 1e4, "rad^(1/2)/s^(5/2)", "shtessel2012: dk1/dt while k1 <= k1_min"),
    ParamSpec("noise_gain", 0.0, 0.0, 100.0, "", "dead band mu = delta + noise_gain * sigma_s, sigma_s the online noise estimate of s (0 = off: mu = delta)"),
    ParamSpec("noise_window", 1.0, 1e-3, 1e3, "s", "time constant of the online estimate sigma_s"),
    ParamSpec("linear_gain", 0.0, 0.0, 1e4, "1/s", "k3 of the linear correction term -k3 s in the torque (Moreno & Osorio 2008; 0 = paper)"),
    ParamSpec("k1_switch", "s", unit="", description="eq. 36's k1 switch: 's' |s| > delta (our reading), 'e' |e| > delta (as printed)", choices=("s", "e")),
    KINEMATICS,
    ParamSpec(
        "adaptive_gains",
        "per_axis",
        description="'per_axis': k1, k2 per axis on |s_i|; 'scalar': one k1, k2 on ||s|| (||e||), k1 ||s||^(1/2) sgn(s) (the proof's form, eqs. 54-56)",
        choices=("per_axis", "scalar"),
    ),
)


_TWO_PI = 2.0 * np.pi


def attitude_error(eta: np.ndarray, eta_d: np.ndarray) -> np.ndarray:
    """``eta - eta_d`` with every component wrapped to [-pi, pi)."""
    return (eta - eta_d + np.pi) % _TWO_PI - np.pi


def gyroscopic(omega: np.ndarray, inertia: np.ndarray) -> np.ndarray:
    """``omega x (I omega)`` for a diagonal inertia, over the last axis (any leading batch axes)."""
    ix, iy, iz = inertia
    coef = np.array([iz - iy, ix - iz, iy - ix])
    return coef * omega[..., _NEXT] * omega[..., _AFTER]


_NEXT, _AFTER = [1, 2, 0], [2, 0, 1]


def hold(frozen: bool | np.ndarray, old: np.ndarray, new: np.ndarray) -> np.ndarray:
    """``new``, except where ``frozen``: a bool for one vehicle or a mask over a batch's leading axis."""
    if frozen is True or frozen is False:
        return old if frozen else new
    return np.where(np.asarray(frozen)[..., None], old, new)


@njit(inline=True)
def euler_kinematics(phi, theta, p, q, r):  # noqa: ANN001, ANN201
    """Eq. 6's ``R(eta) omega`` and ``Rdot(eta, eta_dot) omega``, and what ``R^-1`` needs, as scalars.

    Returns ``(phi_dot, theta_dot, psi_dot, rdw0, rdw1, rdw2, sin phi, cos phi, sin theta,
    cos theta)``, ``cos theta`` kept at least :data:`COS_PITCH_MIN` in magnitude (sign kept).
    ``R^-1 = [[1, 0, -s_th], [0, c_ph, s_ph c_th], [0, -s_ph, c_ph c_th]]`` has no singularity.
    """
    sp, cp, st, ct = math.sin(phi), math.cos(phi), math.sin(theta), math.cos(theta)
    if abs(ct) < COS_PITCH_MIN:
        ct = COS_PITCH_MIN if ct >= 0.0 else -COS_PITCH_MIN
    a = cp * q - sp * r  # theta_dot
    bb = sp * q + cp * r  # cos(theta) psi_dot
    tt = st / ct
    phi_dot = p + tt * bb
    ct2 = ct * ct
    return phi_dot, a, bb / ct, tt * a * phi_dot + bb * a / ct2, -bb * phi_dot, a * phi_dot / ct + bb * st * a / ct2, sp, cp, st, ct


@njit
def _ga_stsmc_step(dt, eta, omega, eta_d, eta_d_dot, eta_d_ddot, c3, inertia, k1, k2, integral, noise, frozen, gains):  # noqa: ANN001, ANN201
    """Eq. 35 and the gain law for a batch: arrays (B, 3), ``frozen`` (B,); gains, integral and ``noise`` updated in place.

    ``gains`` = (gamma1, gamma2, delta, k1_max, k2_max, k2_margin, standard_integral,
    shtessel, shtessel_rate, epsilon, k1_min, eta, noise_gain, noise_window, linear_gain,
    switch_on_e, euler_rates, scalar_gains). ``noise`` (B, 6): previous ``s`` (NaN before the
    first step) and the running mean of ``(s_k - s_(k-1))^2``. Returns the torque and the
    sliding surface, (B, 3) each.
    """
    gamma1, gamma2, delta, k1_max, k2_max, margin, standard = gains[0], gains[1], gains[2], gains[3], gains[4], gains[5], gains[6]
    shtessel, rate, epsilon, k1_min, grow_min, noise_gain, window = gains[7], gains[8], gains[9], gains[10], gains[11], gains[12], gains[13]
    alpha = min(1.0, dt / window)
    k3 = gains[14]
    on_e = gains[15] != 0.0  # k1_switch 'e': the paper adaptation switches on |e| (eq. 36 as printed)
    euler, scalar = gains[16] != 0.0, gains[17] != 0.0
    nb = eta.shape[0]
    tau = np.empty((nb, 3))
    surface = np.empty((nb, 3))
    work = np.empty((5, 3))  # rows: eta_dot (or omega), Rdot omega, e, de, the law's angular acceleration v
    ix, iy, iz = inertia[0], inertia[1], inertia[2]
    for b in range(nb):
        wx, wy, wz = omega[b, 0], omega[b, 1], omega[b, 2]
        gx, gy, gz = (iz - iy) * wy * wz, (ix - iz) * wz * wx, (iy - ix) * wx * wy
        sp = cp = st = ct = 0.0
        if euler:
            work[0, 0], work[0, 1], work[0, 2], work[1, 0], work[1, 1], work[1, 2], sp, cp, st, ct = euler_kinematics(eta[b, 0], eta[b, 1], wx, wy, wz)
        else:
            work[0, 0], work[0, 1], work[0, 2] = wx, wy, wz
        s2 = e2 = 0.0
        for i in range(3):
            e = (eta[b, i] - eta_d[b, i] + math.pi) % _TWO_PI - math.pi
            de = work[0, i] - eta_d_dot[b, i]
            s = c3[i] * e + de
            surface[b, i], work[2, i], work[3, i] = s, e, de
            s2 += s * s
            e2 += e * e
            if noise_gain > 0.0:
                prev = noise[b, i]
                if prev == prev:  # not NaN: a previous sample exists
                    d = s - prev
                    noise[b, 3 + i] += alpha * (d * d - noise[b, 3 + i])
                noise[b, i] = s
        norm_s, norm_e = math.sqrt(s2), math.sqrt(e2)
        mu_all = delta + noise_gain * math.sqrt(0.5 * (noise[b, 3] + noise[b, 4] + noise[b, 5])) if noise_gain > 0.0 else delta
        for i in range(3):
            s, e, de = surface[b, i], work[2, i], work[3, i]
            sg = 1.0 if s > 0.0 else (-1.0 if s < 0.0 else 0.0)
            abs_s = norm_s if scalar else abs(s)  # scalar gains: the proof's ||s|| (eqs. 54-56)
            z = integral[b, i] if standard else k2[b, i] * integral[b, i]
            acc = eta_d_ddot[b, i] - work[1, i] if euler else eta_d_ddot[b, i]
            work[4, i] = acc - c3[i] * de - k1[b, i] * (sg * math.sqrt(abs_s)) - k3 * s - z
            if scalar:
                mu, abs_e = mu_all, norm_e
            else:
                mu, abs_e = (delta + noise_gain * math.sqrt(0.5 * noise[b, 3 + i]) if noise_gain > 0.0 else delta), abs(e)
            if not frozen[b]:
                integral[b, i] += dt * (k2[b, i] * sg if standard else sg)
                if shtessel:
                    if k1[b, i] > k1_min:
                        k1n = k1[b, i] + dt * (rate if abs_s > mu else -rate)
                    else:
                        k1n = k1[b, i] + dt * grow_min
                    k1n = min(k1n, k1_max)
                    k1[b, i] = k1n
                    k2[b, i] = min(max(2.0 * epsilon * k1n, margin * k1n * k1n / 4.0), k2_max)
                else:
                    k1n = k1[b, i] + gamma1 * dt if (abs_e if on_e else abs_s) > mu else k1[b, i]
                    k1n = min(k1n, k1_max)
                    k1[b, i] = k1n
                    k2[b, i] = min(max(k2[b, i] + gamma2 * dt * abs_s, margin * k1n * k1n / 4.0), k2_max)
        v0, v1, v2 = work[4, 0], work[4, 1], work[4, 2]
        if euler:  # tau = g^-1 (...) = I R^-1 (...) + w x I w
            v0, v1, v2 = v0 - st * v2, cp * v1 + sp * ct * v2, -sp * v1 + cp * ct * v2
        tau[b, 0], tau[b, 1], tau[b, 2] = ix * v0 + gx, iy * v1 + gy, iz * v2 + gz
    return tau, surface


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

    def __init__(self, params: Mapping[str, Any] | None = None, inertia: Sequence[float] = (0.035, 0.035, 0.06), batch: int | None = None) -> None:
        p = resolve(PARAMS, params, self.name)
        self.batch = batch
        self.c3 = np.array(p["c3"], dtype=float)
        self.gamma1, self.gamma2, self.delta = p["gamma1"], p["gamma2"], p["delta"]
        self.k1_max, self.k2_max, self.k2_margin = p["k1_max"], p["k2_max"], p["k2_margin"]
        self.standard_integral = p["integral_form"] == "standard"
        self.adaptation = p["adaptation"]
        self._k_init = (p["k1_init"], p["k2_init"])
        if p["k2_init"] <= p["k1_init"] ** 2 / 4:
            raise ValueError("parameters 'ga_stsmc.k2_init' must exceed k1_init^2/4")
        shtessel = self.adaptation == "shtessel2012"
        if shtessel and not self.standard_integral:
            raise ValueError("parameter 'ga_stsmc.adaptation' = 'shtessel2012' needs 'ga_stsmc.integral_form' = 'standard' (dv/dt = -k2 sgn(s))")
        self.inertia = np.asarray(inertia, dtype=float)
        self.switch_on_e = p["k1_switch"] == "e"
        self._gains = (
            *(float(x) for x in (self.gamma1, self.gamma2, self.delta, self.k1_max, self.k2_max, self.k2_margin, self.standard_integral, shtessel)),
            *(float(p[k]) for k in ("shtessel_rate", "shtessel_epsilon", "k1_min", "shtessel_eta", "noise_gain", "noise_window", "linear_gain")),
            float(self.switch_on_e),
            float(p["kinematics"] == "euler_rates"),
            float(p["adaptive_gains"] == "scalar"),
        )
        self.reset()

    def reset(self) -> None:
        """Gains back to their initial values, integral to zero."""
        shape = (3,) if self.batch is None else (self.batch, 3)
        k1, k2 = float(self._k_init[0]), float(self._k_init[1])
        if self._gains[7] and k1 < self._gains[10]:  # shtessel2012 from below its floor: start at k1_min (eta would take seconds)
            k1 = self._gains[10]
            k2 = max(k2, 2.0 * self._gains[9] * k1, self.k2_margin * k1 * k1 / 4.0)
        self.k1 = np.full(shape, k1)
        self.k2 = np.full(shape, k2)
        self.integral = np.zeros(shape)
        self.noise = np.full((1 if self.batch is None else self.batch, 6), np.nan)
        self.noise[:, 3:] = 0.0
        self.sliding_surface = np.zeros(shape)
        self._frozen = np.zeros(1 if self.batch is None else self.batch, dtype=bool)
        self._state_rows = (self.k1.reshape(-1, 3), self.k2.reshape(-1, 3), self.integral.reshape(-1, 3))  # views: updated in place

    def freeze_adaptation(self, frozen: bool | np.ndarray) -> None:
        """Pause gain adaptation and the integral (rotors saturated); a mask per vehicle for a batch."""
        self._frozen[:] = frozen

    def update(
        self,
        dt: float,
        eta: np.ndarray,
        omega: np.ndarray,
        eta_d: np.ndarray,
        eta_d_dot: np.ndarray,
        eta_d_ddot: np.ndarray,
    ) -> np.ndarray:
        """Body torque (N m), eq. 35. Arrays are ``(3,)``, or ``(B, 3)`` for a batch of vehicles."""
        k1, k2, z = self._state_rows
        args = [np.asarray(a, dtype=float).reshape(-1, 3) for a in (eta, omega, eta_d, eta_d_dot, eta_d_ddot)]
        tau, s = _ga_stsmc_step(dt, *args, self.c3, self.inertia, k1, k2, z, self.noise, self._frozen, self._gains)
        if self.batch is None:
            tau, s = tau[0], s[0]
        self.sliding_surface = s
        return tau

    @property
    def dead_band(self) -> np.ndarray:
        """The dead band ``mu = delta + noise_gain * sigma_s`` per axis (rad/s), as the last update used it."""
        var = 0.5 * self.noise[:, 3:]
        if self._gains[17]:  # scalar gains: one dead band on ||s||
            var = np.repeat(var.sum(axis=1, keepdims=True), 3, axis=1)
        mu = self.delta + self._gains[12] * np.sqrt(var)
        return mu[0] if self.batch is None else mu

    def debug(self) -> dict[str, np.ndarray]:
        """Internals for analysis: s, k1, k2 and the dead band."""
        return {"sliding_surface": self.sliding_surface.copy(), "k1": self.k1.copy(), "k2": self.k2.copy(), "dead_band": self.dead_band}
