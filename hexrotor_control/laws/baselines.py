"""Baseline controllers the paper compares against: conventional SMC and PID, both loops.

They broadcast over a leading batch axis (``batch`` sizes their state) and keep the contracts of
:class:`~hexrotor_control.laws.ta_smrc.TaSmrc` (position: state + reference -> specific force) and :class:`~hexrotor_control.laws.ga_stsmc.GaStsmc` (attitude:
attitude + setpoint -> torque), so the graph swaps them by name. Gains are stated in
``config/*.yaml`` and justified in ``docs/controllers.md``.

* ``SmcPosition``: linear surface ``S = de + lam e``;
  ``u = g e3 + a_d - lam de - ks S - K sat(S / phi)``.
* ``PidPosition``: ``u = g e3 + a_d - kp e - ki int e - kd de``, integral clamped and held
  while the output is limited.
* ``SmcAttitude``: ``s = c e + de``; ``tau = I (-c de + eta_dd_d - ks s - K sat(s / phi)) + w x I w``.
* ``PidAttitude``: ``tau = -I (kp e + ki int e + kd de)``: a plain PID in angular
  acceleration units, no model terms.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from hexrotor_control.laws.ga_stsmc import attitude_error, gyroscopic, hold
from hexrotor_control.laws.params import ParamSpec, resolve
from hexrotor_control.laws.types import PositionReference

V3 = (1.0, 1.0, 1.0)


def _sat(x: np.ndarray) -> np.ndarray:
    return np.minimum(np.maximum(x, -1.0), 1.0)


class _Integrating:
    """Shared integrator bookkeeping: clamp and hold while frozen (anti-windup)."""

    integral_max: float

    def reset(self) -> None:
        """Zero the integral."""
        self.integral = np.zeros(3 if self.batch is None else (self.batch, 3))
        self._frozen = False

    def freeze_adaptation(self, frozen: bool | np.ndarray) -> None:
        """Hold the integral while the actuators or limits are saturated (a mask per vehicle for a batch)."""
        self._frozen = frozen

    def _integrate(self, dt: float, e: np.ndarray) -> None:
        if self._frozen is not True:
            new = np.minimum(np.maximum(self.integral + dt * e, -self.integral_max), self.integral_max)
            self.integral = hold(self._frozen, self.integral, new)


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
        self.lam, self.ks, self.K = (np.array(p[k]) for k in ("lam", "ks", "K"))
        self.phi = p["boundary"]
        self.g = gravity
        self.reset()

    def reset(self) -> None:
        """No state besides the surface (kept for debug output)."""
        self.sliding_surface = np.zeros(3 if self.batch is None else (self.batch, 3))

    def freeze_adaptation(self, frozen: bool) -> None:
        """Nothing adapts in conventional SMC."""

    def update(self, dt: float, position: np.ndarray, velocity: np.ndarray, ref: PositionReference) -> np.ndarray:
        """Desired specific force (m/s^2, world)."""
        e, de = position - ref.position, velocity - ref.velocity
        s = de + self.lam * e
        self.sliding_surface = s
        u = ref.acceleration - self.lam * de - self.ks * s - self.K * _sat(s / self.phi)
        u[..., 2] += self.g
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
        self.kp, self.ki, self.kd = (np.array(p[k]) for k in ("kp", "ki", "kd"))
        self.integral_max = p["integral_max"]
        self.g = gravity
        self.reset()

    def update(self, dt: float, position: np.ndarray, velocity: np.ndarray, ref: PositionReference) -> np.ndarray:
        """Desired specific force (m/s^2, world)."""
        e, de = position - ref.position, velocity - ref.velocity
        u = ref.acceleration - self.kp * e - self.ki * self.integral - self.kd * de
        u[..., 2] += self.g
        self._integrate(dt, e)
        return u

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
    )

    def __init__(self, params: Mapping[str, Any] | None = None, inertia: Sequence[float] = (0.035, 0.035, 0.06), batch: int | None = None) -> None:
        p = resolve(self.PARAMS, params, self.name)
        self.batch = batch
        self.c, self.ks, self.K = (np.array(p[k]) for k in ("c", "ks", "K"))
        self.phi = p["boundary"]
        self.inertia = np.asarray(inertia, dtype=float)
        self.reset()

    def reset(self) -> None:
        """No state besides the surface."""
        self.sliding_surface = np.zeros(3 if self.batch is None else (self.batch, 3))

    def freeze_adaptation(self, frozen: bool) -> None:
        """Nothing adapts in conventional SMC."""

    def update(self, dt, eta, omega, eta_d, eta_d_dot, eta_d_ddot) -> np.ndarray:  # noqa: ANN001
        """Body torque (N m)."""
        e = attitude_error(eta, eta_d)
        de = omega - eta_d_dot
        s = self.c * e + de
        self.sliding_surface = s
        return self.inertia * (-self.c * de + eta_d_ddot - self.ks * s - self.K * _sat(s / self.phi)) + gyroscopic(omega, self.inertia)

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
    )

    def __init__(self, params: Mapping[str, Any] | None = None, inertia: Sequence[float] = (0.035, 0.035, 0.06), batch: int | None = None) -> None:
        p = resolve(self.PARAMS, params, self.name)
        self.batch = batch
        self.kp, self.ki, self.kd = (np.array(p[k]) for k in ("kp", "ki", "kd"))
        self.integral_max = p["integral_max"]
        self.inertia = np.asarray(inertia, dtype=float)
        self.reset()

    def update(self, dt, eta, omega, eta_d, eta_d_dot, eta_d_ddot) -> np.ndarray:  # noqa: ANN001
        """Body torque (N m)."""
        e = attitude_error(eta, eta_d)
        de = omega - eta_d_dot
        tau = -self.inertia * (self.kp * e + self.ki * self.integral + self.kd * de)
        self._integrate(dt, e)
        return tau

    def debug(self) -> dict[str, np.ndarray]:
        """Internals: integral state."""
        return {"integral": self.integral.copy()}
