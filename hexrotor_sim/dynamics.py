"""The truth model: full nonlinear 6-DOF rigid body of the hexarotor.

State (13 floats, world frame ``world`` ENU, body frame ``base_link`` FLU)::

    p (3)  position in world, m
    v (3)  velocity in world, m/s
    q (4)  attitude quaternion [x, y, z, w], body -> world
    w (3)  angular velocity in body, rad/s

Equations (no small-angle shortcut, no R ~ I)::

    m dv/dt = R(q) [0, 0, T] - m g e3 + m d_v(t)        (d_v is an acceleration, m/s^2)
              + c_d (v_wind(t) - v)                     (linear drag against the wind, if set)
    dq/dt   = 1/2 q (x) [w, 0]
    I dw/dt = tau - w x I w + I d_w(t)                  (d_w is an angular acceleration, rad/s^2)

with [T, tau] = M (eta * Omega^2) (eq. 37; eta the per-rotor efficiency, 1 when healthy).

Integration: classic RK4 with a fixed step (default 1 ms), rotor commands held constant over
the step (zero-order hold). With a motor time constant the rotor speed follows the exact
first-order response to the held command inside the step, evaluated at each RK4 stage.
The quaternion is renormalised after every step.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from .airframe import Airframe

#: A disturbance source: time -> (d_v m/s^2 world, d_w rad/s^2 body, wind velocity m/s world).
DisturbanceFn = Callable[[float], tuple[tuple[float, float, float], tuple[float, float, float], tuple[float, float, float]]]

_ZERO3 = (0.0, 0.0, 0.0)


def no_disturbance(t: float) -> tuple[tuple[float, float, float], tuple[float, float, float], tuple[float, float, float]]:
    """Disturbance source that is zero at all times (no wind)."""
    return _ZERO3, _ZERO3, _ZERO3


@dataclass
class RotorFault:
    """From ``time`` on, rotor ``rotor`` (1-based) delivers ``efficiency`` of its thrust and drag."""

    rotor: int
    time: float
    efficiency: float = 0.0


class Plant:
    """Fixed-step RK4 simulator of the hexarotor rigid body.

    Parameters
    ----------
    airframe : Airframe
        The *true* vehicle (may differ from the controllers' nominal model).
    dt : float
        Integration step, s (default 1 ms).
    disturbance : callable, optional
        ``t -> (d_v, d_w)``; see :data:`DisturbanceFn`.
    motor_time_constant : float
        First-order rotor lag, s; 0 means the rotor speed equals the command.
    drag_coefficient : float
        Linear drag against the wind, N s/m: adds ``c / m (v_wind - v)`` to the acceleration.
    faults : sequence of RotorFault
        Rotor failures or efficiency losses.
    """

    def __init__(
        self,
        airframe: Airframe,
        dt: float = 1e-3,
        disturbance: DisturbanceFn | None = None,
        motor_time_constant: float = 0.0,
        faults: Sequence[RotorFault] = (),
        drag_coefficient: float = 0.0,
    ) -> None:
        if not (0.0 < dt <= 4e-3):
            raise ValueError(f"dt must be in (0, 4 ms], got {dt}")
        if motor_time_constant < 0:
            raise ValueError("motor_time_constant must be >= 0")
        self.airframe = airframe
        self.dt = float(dt)
        self.disturbance = disturbance or no_disturbance
        self.motor_time_constant = float(motor_time_constant)
        self.faults = sorted(faults, key=lambda f: f.time)
        self._m = airframe.mass
        self._drag = float(drag_coefficient) / airframe.mass
        self._g = airframe.gravity
        self._ixx, self._iyy, self._izz = airframe.inertia
        self._alloc_rows = [tuple(float(x) for x in row) for row in airframe.allocation_matrix]
        self.t = self._t0 = 0.0
        self.steps = 0
        self.state = [0.0] * 13
        self.state[9] = 1.0
        self.rotor_speed = [airframe.hover_speed] * 6
        self.command = list(self.rotor_speed)
        self.efficiency = [1.0] * 6

    # ------------------------------------------------------------------ set-up
    def reset(
        self,
        position: Sequence[float] = (0.0, 0.0, 0.0),
        velocity: Sequence[float] = (0.0, 0.0, 0.0),
        quaternion: Sequence[float] = (0.0, 0.0, 0.0, 1.0),
        angular_velocity: Sequence[float] = (0.0, 0.0, 0.0),
        rotor_speed: Sequence[float] | None = None,
        t: float = 0.0,
    ) -> None:
        """Set the state; rotors start at hover speed unless given."""
        qn = math.sqrt(sum(c * c for c in quaternion))
        self.state = [*map(float, position), *map(float, velocity), *(c / qn for c in quaternion), *map(float, angular_velocity)]
        speeds = self.airframe.hover_speed if rotor_speed is None else None
        self.rotor_speed = [speeds] * 6 if speeds is not None else [float(w) for w in rotor_speed]
        self.command = list(self.rotor_speed)
        self.t = self._t0 = float(t)
        self.steps = 0
        self.efficiency = [1.0] * 6
        self._apply_faults()

    def set_command(self, rotor_speed: Sequence[float]) -> None:
        """Hold these rotor speed commands (rad/s) from now on; clamped to the rotor's range."""
        lo, hi = self.airframe.rotor_speed_min, self.airframe.rotor_speed_max
        cmd = []
        for w in rotor_speed:
            w = float(w)
            if not math.isfinite(w):
                raise ValueError(f"non-finite rotor speed command {w}")
            cmd.append(lo if w < lo else hi if w > hi else w)
        if len(cmd) != 6:
            raise ValueError("need six rotor speeds")
        self.command = cmd

    # ---------------------------------------------------------------- dynamics
    def _wrench(self, speeds: Sequence[float]) -> tuple[float, float, float, float]:
        e = self.efficiency
        sq = [e[i] * speeds[i] * speeds[i] for i in range(6)]
        r0, r1, r2, r3 = self._alloc_rows
        return (
            sum(a * b for a, b in zip(r0, sq)),
            sum(a * b for a, b in zip(r1, sq)),
            sum(a * b for a, b in zip(r2, sq)),
            sum(a * b for a, b in zip(r3, sq)),
        )

    def derivative(self, s: Sequence[float], wrench: Sequence[float], t: float) -> list[float]:
        """Time derivative of the 13-state for a given thrust/torque and time."""
        _, _, _, vx, vy, vz, qx, qy, qz, qw, wx, wy, wz = s
        thrust, tx, ty, tz = wrench
        dv, dw, wind = self.disturbance(t)
        if self._drag:
            k = self._drag
            dv = (dv[0] + k * (wind[0] - vx), dv[1] + k * (wind[1] - vy), dv[2] + k * (wind[2] - vz))
        a = thrust / self._m
        # third column of R(q) times T/m
        ax = a * 2.0 * (qx * qz + qw * qy)
        ay = a * 2.0 * (qy * qz - qw * qx)
        az = a * (1.0 - 2.0 * (qx * qx + qy * qy))
        ixx, iyy, izz = self._ixx, self._iyy, self._izz
        return [
            vx,
            vy,
            vz,
            ax + dv[0],
            ay + dv[1],
            az - self._g + dv[2],
            0.5 * (qw * wx + qy * wz - qz * wy),
            0.5 * (qw * wy + qz * wx - qx * wz),
            0.5 * (qw * wz + qx * wy - qy * wx),
            -0.5 * (qx * wx + qy * wy + qz * wz),
            (tx + (iyy - izz) * wy * wz) / ixx + dw[0],
            (ty + (izz - ixx) * wz * wx) / iyy + dw[1],
            (tz + (ixx - iyy) * wx * wy) / izz + dw[2],
        ]

    def _apply_faults(self) -> None:
        for f in self.faults:
            if f.time <= self.t + 1e-12:
                self.efficiency[f.rotor - 1] = f.efficiency

    def step(self) -> None:
        """Advance one fixed step ``dt`` with RK4 and zero-order-held commands."""
        h = self.dt
        t = self.t
        s = self.state
        tau_m = self.motor_time_constant
        if tau_m > 0.0:
            w0, cmd = self.rotor_speed, self.command
            e_half, e_full = math.exp(-0.5 * h / tau_m), math.exp(-h / tau_m)
            sp_half = [c + (w - c) * e_half for w, c in zip(w0, cmd)]
            sp_full = [c + (w - c) * e_full for w, c in zip(w0, cmd)]
            u0, u1, u2 = self._wrench(w0), self._wrench(sp_half), self._wrench(sp_full)
        else:
            sp_full = self.command
            u0 = u1 = u2 = self._wrench(sp_full)
        k1 = self.derivative(s, u0, t)
        s2 = [a + 0.5 * h * b for a, b in zip(s, k1)]
        k2 = self.derivative(s2, u1, t + 0.5 * h)
        s3 = [a + 0.5 * h * b for a, b in zip(s, k2)]
        k3 = self.derivative(s3, u1, t + 0.5 * h)
        s4 = [a + h * b for a, b in zip(s, k3)]
        k4 = self.derivative(s4, u2, t + h)
        h6 = h / 6.0
        new = [a + h6 * (b + 2.0 * c + 2.0 * d + e) for a, b, c, d, e in zip(s, k1, k2, k3, k4)]
        qn = 1.0 / math.sqrt(new[6] ** 2 + new[7] ** 2 + new[8] ** 2 + new[9] ** 2)
        for i in range(6, 10):
            new[i] *= qn
        self.state = new
        self.rotor_speed = list(sp_full)
        self.steps += 1
        self.t = self._t0 + self.steps * h  # no accumulated round-off in time
        if self.faults:
            self._apply_faults()

    # ----------------------------------------------------------------- access
    @property
    def position(self) -> np.ndarray:
        """Position in ``world``, m."""
        return np.array(self.state[0:3])

    @property
    def velocity(self) -> np.ndarray:
        """Velocity in ``world``, m/s."""
        return np.array(self.state[3:6])

    @property
    def quaternion(self) -> np.ndarray:
        """Attitude quaternion ``[x, y, z, w]``, body -> world."""
        return np.array(self.state[6:10])

    @property
    def angular_velocity(self) -> np.ndarray:
        """Angular velocity in ``base_link``, rad/s."""
        return np.array(self.state[10:13])

    def angular_momentum_world(self) -> np.ndarray:
        """Angular momentum R I w in ``world`` (for conservation tests), kg m^2/s."""
        from .rotation import rotate

        ixx, iyy, izz = self.airframe.inertia
        wx, wy, wz = self.state[10:13]
        return np.array(rotate(tuple(self.state[6:10]), (ixx * wx, iyy * wy, izz * wz)))
