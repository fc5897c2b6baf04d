"""Attitude calculation: desired specific force -> roll/pitch setpoints and thrust (§3.3).

Eqs. 21-28 with ``u`` the desired specific force (gravity compensated, m/s^2, world)::

    T     = m |u|
    phi_d = asin((u_x sin psi_d - u_y cos psi_d) / |u|)
    theta_d = atan2(u_x cos psi_d + u_y sin psi_d, u_z)

Limits the paper does not state, applied in this order (``docs/controllers.md``):

1. ``u_z`` is raised to at least ``thrust_min / m``: a multirotor cannot pull itself down,
   so when the law asks for ``u_z <= 0`` (a downward acceleration beyond g) the vehicle
   gets the least thrust it may use, level-limited by step 2, and falls.
2. the tilt ``atan(|u_xy| / u_z)`` is limited to ``tilt_max`` by shrinking ``u_xy``
   (altitude first).
3. ``T`` is clipped to ``[thrust_min, thrust_max]`` keeping the direction.

``enabled: false`` applies none of them (eqs. 21-28 alone, ``u_z <= 0`` giving a pitch past
90 deg): only the ideal-attitude point mass (``hexrotor_sim.plant.section_models``) can fly that.

``saturated`` is true when any limit changed ``u``; the position law uses it to stop its
adaptation/integrators (anti-windup).
"""

from __future__ import annotations

import math

import numpy as np

from hexrotor_control.laws.params import ParamSpec, resolve
from hexrotor_control.laws.types import AttitudeSetpoint
from hexrotor_sim._jit import njit

PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("tilt_max_deg", 35.0, 1.0, 80.0, "deg", "largest roll/pitch tilt the position loop may command"),
    ParamSpec("thrust_min_ratio", 0.1, 0.0, 1.0, "", "least collective thrust as a fraction of the weight"),
    ParamSpec("thrust_max_ratio", 0.85, 0.05, 1.0, "", "largest collective thrust as a fraction of the rotors' maximum (rest is torque headroom)"),
    ParamSpec("enabled", True, description="apply the limits; false: eqs. 21-28 alone (for the ideal-attitude section model, plant/section_models.py)"),
)


class AttitudeCalculation:
    """Map specific force to attitude setpoint and collective thrust, with limits.

    Parameters
    ----------
    mass : float
        Nominal mass used by the controller, kg.
    gravity : float
        m/s^2.
    max_thrust : float
        Collective thrust with every rotor at full speed, N.
    params : mapping, optional
        Values for :data:`PARAMS`.
    """

    PARAMS = PARAMS

    def __init__(self, mass: float, gravity: float, max_thrust: float, params: dict | None = None) -> None:
        p = resolve(PARAMS, params, "limits")
        self.mass = mass
        self.tan_tilt = math.tan(math.radians(p["tilt_max_deg"]))
        self.thrust_min = p["thrust_min_ratio"] * mass * gravity
        self.thrust_max = p["thrust_max_ratio"] * max_thrust
        self.enabled = bool(p["enabled"])
        if self.thrust_max <= max(self.thrust_min, mass * gravity):
            raise ValueError("limits.thrust_max_ratio leaves no thrust margin above the weight")

    def __call__(self, u: np.ndarray, yaw: float) -> AttitudeSetpoint:
        """Setpoint for desired specific force ``u`` and yaw ``yaw`` (rad).

        ``u`` of shape ``(B, 3)`` (a batch) gives a setpoint of arrays (B,); a row that is not
        finite gives NaN there instead of raising.
        """
        limits = (self.mass, self.tan_tilt, self.thrust_min, self.thrust_max, self.enabled)
        u = np.asarray(u, dtype=float)
        if u.ndim == 2:
            out = _setpoints(u, float(yaw), *limits)
            return AttitudeSetpoint(out[:, 0], out[:, 1], out[:, 2], out[:, 3], out[:, 4] > 0.5, out[:, 5:8])
        ux, uy, uz = float(u[0]), float(u[1]), float(u[2])
        if not (math.isfinite(ux) and math.isfinite(uy) and math.isfinite(uz)):
            raise ValueError(f"non-finite specific force {u}")
        roll, pitch, yaw, t, sat, fx, fy, fz = _setpoint(ux, uy, uz, float(yaw), *limits)
        return AttitudeSetpoint(roll, pitch, yaw, t, sat, np.array([fx, fy, fz]))


@njit
def _setpoint(ux: float, uy: float, uz: float, yaw: float, mass: float, tan_tilt: float, thrust_min: float, thrust_max: float, enabled: bool):  # noqa: ANN202
    """Eqs. 21-28 with the limits (module docstring; none unless ``enabled``) for one specific force: roll, pitch, yaw, thrust, saturated, force."""
    sat = False
    if not enabled:
        n = math.sqrt(ux * ux + uy * uy + uz * uz)
        sy, cy = math.sin(yaw), math.cos(yaw)
        roll = math.asin(max(-1.0, min(1.0, (ux * sy - uy * cy) / n))) if n > 0.0 else 0.0
        return roll, math.atan2(ux * cy + uy * sy, uz), yaw, mass * n, sat, ux, uy, uz
    uz_min = thrust_min / mass
    if uz < uz_min:
        uz, sat = uz_min, True
    h = math.hypot(ux, uy)
    hmax = uz * tan_tilt
    if h > hmax:
        s = hmax / h
        ux, uy, sat = ux * s, uy * s, True
    n = math.sqrt(ux * ux + uy * uy + uz * uz)
    t = mass * n
    if t > thrust_max or t < thrust_min:
        t2 = min(max(t, thrust_min), thrust_max)
        k = t2 / t
        ux, uy, uz, n, t, sat = ux * k, uy * k, uz * k, n * k, t2, True
    sy, cy = math.sin(yaw), math.cos(yaw)
    roll = math.asin(max(-1.0, min(1.0, (ux * sy - uy * cy) / n)))
    pitch = math.atan2(ux * cy + uy * sy, uz)
    return roll, pitch, yaw, t, sat, ux, uy, uz


@njit
def _setpoints(u: np.ndarray, yaw: float, mass: float, tan_tilt: float, thrust_min: float, thrust_max: float, enabled: bool) -> np.ndarray:
    """:func:`_setpoint` of every row of ``u`` (B, 3): (B, 8) of roll, pitch, yaw, thrust, saturated, force."""
    out = np.full((u.shape[0], 8), np.nan)
    for b in range(u.shape[0]):
        ux, uy, uz = u[b, 0], u[b, 1], u[b, 2]
        if math.isfinite(ux) and math.isfinite(uy) and math.isfinite(uz):
            r = _setpoint(ux, uy, uz, yaw, mass, tan_tilt, thrust_min, thrust_max, enabled)
            out[b, 0], out[b, 1], out[b, 2], out[b, 3] = r[0], r[1], r[2], r[3]
            out[b, 4], out[b, 5], out[b, 6], out[b, 7] = 1.0 if r[4] else 0.0, r[5], r[6], r[7]
    return out


def force_from_attitude(roll: float, pitch: float, yaw: float, thrust: float, mass: float) -> np.ndarray:
    """Inverse map: specific force of thrust ``thrust`` along body z at ZYX attitude."""
    cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), math.sin(yaw)
    a = thrust / mass
    return a * np.array([cr * sp * cy + sr * sy, cr * sp * sy - sr * cy, cr * cp])
