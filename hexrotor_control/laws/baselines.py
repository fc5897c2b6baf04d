"""Baseline controllers the paper compares against: conventional SMC and PID, both loops.

They broadcast over a leading batch axis (``batch`` sizes their state) and keep the contracts of
:class:`~hexrotor_control.laws.ta_smrc.TaSmrc` (position: state + reference -> specific force) and :class:`~hexrotor_control.laws.ga_stsmc.GaStsmc` (attitude:
attitude + setpoint -> torque), so the graph swaps them by name. Gains are stated in
``config/*.yaml`` and justified in ``docs/controllers.md``.

* ``SmcPosition``: linear surface ``S = de + lam e``;
  ``u = g e3 + a_d - lam de - ks S - K sat(S / phi)``.
* ``PidPosition``: ``u = g e3 + a_d - kp e - ki int e - kd de``, integral clamped and held
  while the output is limited.
* ``SmcAttitude``: ``s = c e + de``, ``de = R omega - eta_d_dot``;
  ``tau = I R^-1 (-c de + eta_dd_d - Rdot omega - ks s - K sat(s / phi)) + w x I w``.
* ``PidAttitude``: ``tau = -I R^-1 (kp e + ki int e + kd de)``: a plain PID in angular
  acceleration units, no model terms.

Both attitude baselines take GA-STSMC's ``kinematics`` (:data:`~hexrotor_control.laws.ga_stsmc.KINEMATICS`):
``R(eta)`` of eq. 6 as above, or ``body_rates`` (R ~ I: ``de = omega - eta_d_dot``, no
``Rdot omega``, ``R^-1 = I``), so a comparison flies all three laws on the same kinematics.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from hexrotor_control.laws import ga_stsmc
from hexrotor_control.laws.ga_stsmc import KINEMATICS, euler_kinematics
from hexrotor_control.laws.params import ParamSpec, resolve
from hexrotor_control.laws.types import PositionReference
from hexrotor_sim._jit import cache_depends_on, njit

V3 = (1.0, 1.0, 1.0)
_TWO_PI = 2.0 * math.pi


@njit
def _sat(x):  # noqa: ANN001, ANN202
    """``x`` clipped to [-1, 1] element-wise, NaN staying NaN (``np.minimum(np.maximum(x, -1), 1)``)."""
    out = np.empty(x.shape)
    for b in range(x.shape[0]):
        for i in range(3):
            v = x[b, i]
            out[b, i] = 1.0 if v > 1.0 else (-1.0 if v < -1.0 else v)
    return out


@njit
def _errors(x, x_d, v, v_d, wrap):  # noqa: ANN001, ANN202
    """``e = x - x_d`` (wrapped to [-pi, pi) for angles) and ``de = v - v_d``, (B, 3) each."""
    e, de = np.empty(x.shape), np.empty(x.shape)
    for b in range(x.shape[0]):
        for i in range(3):
            d = x[b, i] - x_d[b, i]
            e[b, i] = (d + math.pi) % _TWO_PI - math.pi if wrap else d
            de[b, i] = v[b, i] - v_d[b, i]
    return e, de


@njit
def _integrate(dt, e, integral, frozen, imax):  # noqa: ANN001, ANN202
    """``integral = clip(integral + dt e, -imax, imax)`` in place, on the rows not ``frozen`` (anti-windup)."""
    for b in range(e.shape[0]):
        if not frozen[b]:
            for i in range(3):
                x = integral[b, i] + dt * e[b, i]
                integral[b, i] = min(max(x, -imax), imax) if x == x else x


@njit
def smc_position_step(dt, position, velocity, ref_p, ref_v, ref_a, lam, ks, big_k, phi, g):  # noqa: ANN001, ANN201
    """:class:`SmcPosition` for a batch (arrays (B, 3)): specific force ``u`` and surface ``S``, (B, 3) each."""
    e, de = _errors(position, ref_p, velocity, ref_v, False)
    s = de + lam * e
    u = ref_a - lam * de - ks * s - big_k * _sat(s / phi)
    u[:, 2] += g
    return u, s


@njit
def pid_position_step(dt, position, velocity, ref_p, ref_v, ref_a, kp, ki, kd, imax, g, integral, frozen):  # noqa: ANN001, ANN201
    """:class:`PidPosition` for a batch: ``u`` (B, 3) from the integral before this step; ``integral`` (B, 3) updated in place unless ``frozen`` (B,)."""
    e, de = _errors(position, ref_p, velocity, ref_v, False)
    u = ref_a - kp * e - ki * integral - kd * de
    u[:, 2] += g
    _integrate(dt, e, integral, frozen, imax)
    return u


@njit(inline=True)
def _attitude_rates(b, eta, omega, euler, rates):  # noqa: ANN001, ANN202
    """Vehicle ``b``'s Euler rates (``R omega``; ``omega`` with R ~ I) into ``rates[0]``, ``Rdot omega`` into ``rates[1]``.

    Returns what ``R^-1`` needs: (sin phi, cos phi, sin theta, cos theta).
    """
    wx, wy, wz = omega[b, 0], omega[b, 1], omega[b, 2]
    if euler:
        rates[0, 0], rates[0, 1], rates[0, 2], rates[1, 0], rates[1, 1], rates[1, 2], sp, cp, st, ct = euler_kinematics(eta[b, 0], eta[b, 1], wx, wy, wz)
        return sp, cp, st, ct
    rates[0, 0], rates[0, 1], rates[0, 2] = wx, wy, wz
    rates[1, 0] = rates[1, 1] = rates[1, 2] = 0.0
    return 0.0, 1.0, 0.0, 1.0


@njit(inline=True)
def _body(v0, v1, v2, sp, cp, st, ct):  # noqa: ANN001, ANN202
    """``R^-1 v``: an Euler-angle acceleration as a body angular acceleration (``v`` itself with R ~ I: ``sp = st = 0``, ``cp = ct = 1``)."""
    return v0 - st * v2, cp * v1 + sp * ct * v2, -sp * v1 + cp * ct * v2


@njit
def smc_attitude_step(dt, eta, omega, eta_d, eta_d_dot, eta_d_ddot, c, ks, big_k, phi, inertia, euler):  # noqa: ANN001, ANN201
    """:class:`SmcAttitude` for a batch (arrays (B, 3)): torque and surface, (B, 3) each; ``euler``: R(eta) in the law."""
    nb = eta.shape[0]
    tau, surface, rates, v = np.empty((nb, 3)), np.empty((nb, 3)), np.empty((2, 3)), np.empty(3)
    ix, iy, iz = inertia[0], inertia[1], inertia[2]
    for b in range(nb):
        sp, cp, st, ct = _attitude_rates(b, eta, omega, euler, rates)
        for i in range(3):
            e = (eta[b, i] - eta_d[b, i] + math.pi) % _TWO_PI - math.pi
            de = rates[0, i] - eta_d_dot[b, i]
            s = c[i] * e + de
            surface[b, i] = s
            x = s / phi
            sat = 1.0 if x > 1.0 else (-1.0 if x < -1.0 else x)
            v[i] = -c[i] * de + (eta_d_ddot[b, i] - rates[1, i]) - ks[i] * s - big_k[i] * sat
        v0, v1, v2 = _body(v[0], v[1], v[2], sp, cp, st, ct) if euler else (v[0], v[1], v[2])
        wx, wy, wz = omega[b, 0], omega[b, 1], omega[b, 2]
        tau[b, 0], tau[b, 1], tau[b, 2] = ix * v0 + (iz - iy) * wy * wz, iy * v1 + (ix - iz) * wz * wx, iz * v2 + (iy - ix) * wx * wy
    return tau, surface


@njit
def pid_attitude_step(dt, eta, omega, eta_d, eta_d_dot, eta_d_ddot, kp, ki, kd, imax, inertia, integral, frozen, euler):  # noqa: ANN001, ANN201
    """:class:`PidAttitude` for a batch: torque (B, 3) from the integral before this step; ``integral`` updated in place unless ``frozen``.

    ``euler``: the derivative on the Euler-rate error ``R omega - eta_d_dot`` and the output
    mapped to the body axes by ``R^-1`` (kinematics only: no model terms).
    """
    nb = eta.shape[0]
    tau, err, rates, v = np.empty((nb, 3)), np.empty((nb, 3)), np.empty((2, 3)), np.empty(3)
    for b in range(nb):
        sp, cp, st, ct = _attitude_rates(b, eta, omega, euler, rates)
        for i in range(3):
            e = (eta[b, i] - eta_d[b, i] + math.pi) % _TWO_PI - math.pi
            err[b, i] = e
            v[i] = kp[i] * e + ki[i] * integral[b, i] + kd[i] * (rates[0, i] - eta_d_dot[b, i])
        v0, v1, v2 = _body(v[0], v[1], v[2], sp, cp, st, ct) if euler else (v[0], v[1], v[2])
        tau[b, 0], tau[b, 1], tau[b, 2] = -inertia[0] * v0, -inertia[1] * v1, -inertia[2] * v2
    _integrate(dt, err, integral, frozen, imax)
    return tau


def _v3(x: object) -> np.ndarray:
    """A gain as three floats (one per axis)."""
    return np.ascontiguousarray(np.broadcast_to(np.asarray(x, dtype=float), (3,)))


def _rows(*arrays: np.ndarray) -> list[np.ndarray]:
    """Each array as (B, 3) float rows (a view when it already is one)."""
    return [np.asarray(x, dtype=float).reshape(-1, 3) for x in arrays]


class _Integrating:
    """Shared integrator bookkeeping: clamp and hold while frozen (anti-windup)."""

    integral_max: float

    def reset(self) -> None:
        """Zero the integral."""
        self.integral = np.zeros(3 if self.batch is None else (self.batch, 3))
        self._frozen = np.zeros(1 if self.batch is None else self.batch, dtype=bool)

    def freeze_adaptation(self, frozen: bool | np.ndarray) -> None:
        """Hold the integral while the actuators or limits are saturated (a mask per vehicle for a batch)."""
        self._frozen[:] = frozen


class SmcPosition:
    """Conventional sliding-mode position controller (linear surface, boundary layer)."""

    name = "smc"
    PARAMS: tuple[ParamSpec, ...] = (
        ParamSpec("lam", (4.0, 4.0, 5.0), 0.0, 1e3, "1/s", "surface slope (same as TA-SMRC's c1)"),
        ParamSpec("ks", (6.0, 3.0, 2.0), 0.0, 1e3, "1/s", "linear reaching gain (same as TA-SMRC's a)"),
        ParamSpec("K", (2.5, 2.5, 2.5), 0.0, 1e3, "m/s^2", "switching gain, above the disturbance bound"),
        ParamSpec("boundary", 0.05, 1e-6, 10.0, "m/s", "boundary layer width phi of sat(S/phi)"),
    )

    def __init__(self, params: Mapping[str, Any] | None = None, gravity: float = 9.8, batch: int | None = None) -> None:
        p = resolve(self.PARAMS, params, self.name)
        self.batch = batch
        self.lam, self.ks, self.K = (_v3(p[k]) for k in ("lam", "ks", "K"))
        self.phi = float(p["boundary"])
        self.g = float(gravity)
        self.reset()

    def reset(self) -> None:
        """No state besides the surface (kept for debug output)."""
        self.sliding_surface = np.zeros(3 if self.batch is None else (self.batch, 3))

    def freeze_adaptation(self, frozen: bool) -> None:
        """Nothing adapts in conventional SMC."""

    def update(self, dt: float, position: np.ndarray, velocity: np.ndarray, ref: PositionReference) -> np.ndarray:
        """Desired specific force (m/s^2, world): :func:`smc_position_step`."""
        args = _rows(position, velocity, ref.position, ref.velocity, ref.acceleration)
        u, s = smc_position_step(dt, *args, self.lam, self.ks, self.K, self.phi, self.g)
        if self.batch is None:
            u, s = u[0], s[0]
        self.sliding_surface = s
        return u

    def debug(self) -> dict[str, np.ndarray]:
        """Internals: sliding surface."""
        return {"sliding_surface": self.sliding_surface.copy()}


class PidPosition(_Integrating):
    """PID position controller with acceleration feed-forward."""

    name = "pid"
    PARAMS: tuple[ParamSpec, ...] = (
        ParamSpec("kp", (4.0, 4.0, 6.0), 0.0, 1e3, "1/s^2", "proportional gain"),
        ParamSpec("ki", (1.0, 1.0, 2.0), 0.0, 1e3, "1/s^3", "integral gain"),
        ParamSpec("kd", (4.0, 4.0, 5.0), 0.0, 1e3, "1/s", "derivative gain"),
        ParamSpec("integral_max", 2.0, 0.0, 1e3, "m s", "clamp on each integral component"),
    )

    def __init__(self, params: Mapping[str, Any] | None = None, gravity: float = 9.8, batch: int | None = None) -> None:
        p = resolve(self.PARAMS, params, self.name)
        self.batch = batch
        self.kp, self.ki, self.kd = (_v3(p[k]) for k in ("kp", "ki", "kd"))
        self.integral_max = float(p["integral_max"])
        self.g = float(gravity)
        self.reset()

    def update(self, dt: float, position: np.ndarray, velocity: np.ndarray, ref: PositionReference) -> np.ndarray:
        """Desired specific force (m/s^2, world): :func:`pid_position_step`."""
        args = _rows(position, velocity, ref.position, ref.velocity, ref.acceleration)
        u = pid_position_step(dt, *args, self.kp, self.ki, self.kd, self.integral_max, self.g, self.integral.reshape(-1, 3), self._frozen)
        return u[0] if self.batch is None else u

    def debug(self) -> dict[str, np.ndarray]:
        """Internals: integral state."""
        return {"integral": self.integral.copy()}


class SmcAttitude:
    """Conventional sliding-mode attitude controller (linear surface, boundary layer)."""

    name = "smc"
    PARAMS: tuple[ParamSpec, ...] = (
        ParamSpec("c", (5.0, 5.0, 7.0), 0.0, 1e4, "1/s", "surface slope (same as GA-STSMC's c3)"),
        ParamSpec("ks", (5.0, 5.0, 5.0), 0.0, 1e4, "1/s", "linear reaching gain"),
        ParamSpec("K", (4.0, 4.0, 4.0), 0.0, 1e4, "rad/s^2", "switching gain, above the disturbance bound"),
        ParamSpec("boundary", 0.05, 1e-6, 10.0, "rad/s", "boundary layer width phi"),
        KINEMATICS,
    )

    def __init__(self, params: Mapping[str, Any] | None = None, inertia: Sequence[float] = (0.035, 0.035, 0.06), batch: int | None = None) -> None:
        p = resolve(self.PARAMS, params, self.name)
        self.batch = batch
        self.c, self.ks, self.K = (_v3(p[k]) for k in ("c", "ks", "K"))
        self.phi = float(p["boundary"])
        self.inertia = _v3(inertia)
        self.euler = p["kinematics"] == "euler_rates"
        self.reset()

    def reset(self) -> None:
        """No state besides the surface."""
        self.sliding_surface = np.zeros(3 if self.batch is None else (self.batch, 3))

    def freeze_adaptation(self, frozen: bool) -> None:
        """Nothing adapts in conventional SMC."""

    def update(self, dt, eta, omega, eta_d, eta_d_dot, eta_d_ddot) -> np.ndarray:  # noqa: ANN001
        """Body torque (N m): :func:`smc_attitude_step`."""
        tau, s = smc_attitude_step(dt, *_rows(eta, omega, eta_d, eta_d_dot, eta_d_ddot), self.c, self.ks, self.K, self.phi, self.inertia, self.euler)
        if self.batch is None:
            tau, s = tau[0], s[0]
        self.sliding_surface = s
        return tau

    def debug(self) -> dict[str, np.ndarray]:
        """Internals: sliding surface."""
        return {"sliding_surface": self.sliding_surface.copy()}


class PidAttitude(_Integrating):
    """Plain PID attitude controller in angular-acceleration units (torque = I * output)."""

    name = "pid"
    PARAMS: tuple[ParamSpec, ...] = (
        ParamSpec("kp", (25.0, 25.0, 49.0), 0.0, 1e5, "1/s^2", "proportional gain (wn = c3: 5, 5, 7 rad/s)"),
        ParamSpec("ki", (10.0, 10.0, 10.0), 0.0, 1e5, "1/s^3", "integral gain"),
        ParamSpec("kd", (10.0, 10.0, 14.0), 0.0, 1e4, "1/s", "derivative gain (zeta = 1)"),
        ParamSpec("integral_max", 1.0, 0.0, 1e3, "rad s", "clamp on each integral component"),
        KINEMATICS,
    )

    def __init__(self, params: Mapping[str, Any] | None = None, inertia: Sequence[float] = (0.035, 0.035, 0.06), batch: int | None = None) -> None:
        p = resolve(self.PARAMS, params, self.name)
        self.batch = batch
        self.kp, self.ki, self.kd = (_v3(p[k]) for k in ("kp", "ki", "kd"))
        self.integral_max = float(p["integral_max"])
        self.inertia = _v3(inertia)
        self.euler = p["kinematics"] == "euler_rates"
        self.reset()

    def update(self, dt, eta, omega, eta_d, eta_d_dot, eta_d_ddot) -> np.ndarray:  # noqa: ANN001
        """Body torque (N m): :func:`pid_attitude_step`."""
        args = _rows(eta, omega, eta_d, eta_d_dot, eta_d_ddot)
        tau = pid_attitude_step(dt, *args, self.kp, self.ki, self.kd, self.integral_max, self.inertia, self.integral.reshape(-1, 3), self._frozen, self.euler)
        return tau[0] if self.batch is None else tau

    def debug(self) -> dict[str, np.ndarray]:
        """Internals: integral state."""
        return {"integral": self.integral.copy()}


#: the attitude steps inline GA-STSMC's kinematics: an edit there recompiles them
cache_depends_on((smc_attitude_step, pid_attitude_step), (ga_stsmc,))
