"""Failsafes and the input parameters the loops validate. No ROS import.

* the parameter specs shared by the nodes' input checks (``inputs.*``, :data:`INPUT_PARAMS`)
  and failsafes (``failsafe.*``), declared by the loops (:mod:`hexrotor_control.laws.loops`);
* :class:`AttitudeFailsafe` / :class:`PositionFailsafe`: what each loop does when an input
  has not been fresh for its timeout (ages in the graph's time, i.e. sim time)
  (``docs/reliability.md``).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from hexrotor_control.laws.params import ParamSpec, resolve
from hexrotor_control.laws.types import AttitudeSetpoint, PositionReference

NS_PER_S = 1_000_000_000

#: Input limits shared by every node (``inputs.*`` parameters of each node).
INPUT_PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("max_position", 1e4, 1.0, 1e7, "m", "largest |position| accepted in odometry, references and goals"),
    ParamSpec("max_speed", 100.0, 0.1, 1e4, "m/s", "largest |velocity| accepted"),
    ParamSpec("max_acceleration", 100.0, 0.1, 1e4, "m/s^2", "largest |acceleration| accepted in references"),
    ParamSpec("max_body_rate", 100.0, 0.1, 1e4, "rad/s", "largest |angular velocity| accepted in odometry"),
    ParamSpec("quaternion_tolerance", 1e-3, 1e-9, 0.5, "", "largest | |q| - 1 | accepted"),
    ParamSpec("future_tolerance", 0.5, 0.0, 60.0, "s", "a stamp later than the node's clock by more than this is refused"),
    ParamSpec("max_age", 1.0, 0.0, 3600.0, "s", "a stamp older than the node's clock by more than this is refused (0 = no limit)"),
)

#: Lockstep wait for a missing input, shared by both controller nodes (``failsafe.input_wait``).
INPUT_WAIT = ParamSpec("input_wait", 1.0, 0.05, 600.0, "s", "lockstep: wall time a tick waits for a missing input before going on without it")

#: Failsafe settings of the attitude node (``failsafe.*``).
ATTITUDE_FAILSAFE_PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("odometry_timeout", 0.1, 0.0, 60.0, "s", "odometry older than this: open-loop descent, then motors cut"),
    ParamSpec("setpoint_timeout", 0.5, 0.0, 60.0, "s", "setpoints older than this: level attitude, thrust held, then descent"),
    ParamSpec("hold_time", 1.0, 0.0, 600.0, "s", "setpoint lost: time level with the last thrust before descending"),
    ParamSpec("descent_rate", 0.5, 0.05, 10.0, "m/s", "setpoint lost: vertical speed of the descent"),
    ParamSpec("descent_gain", 2.0, 0.1, 50.0, "1/s", "setpoint lost: vertical-speed gain of the descent"),
    ParamSpec("open_loop_thrust_ratio", 0.9, 0.0, 1.5, "", "odometry lost: collective thrust on equal rotor speeds, fraction of the weight"),
    ParamSpec("cut_after", 2.0, 0.0, 600.0, "s", "odometry lost: time of open-loop descent before the motors are cut"),
    ParamSpec("setpoint_tilt_max_deg", 60.0, 1.0, 89.0, "deg", "setpoints tilted more than this are refused as out of range"),
    INPUT_WAIT,
)

#: Failsafe settings of the position node (``failsafe.*``).
POSITION_FAILSAFE_PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("odometry_timeout", 0.1, 0.0, 60.0, "s", "odometry older than this: level setpoint at hover thrust"),
    ParamSpec("reference_timeout", 0.5, 0.0, 60.0, "s", "reference older than this: hold the position where it was lost"),
    INPUT_WAIT,
)


# -------------------------------------------------------------------- failsafes
NOMINAL = "nominal"


class AttitudeFailsafe:
    """The attitude node's failsafe modes (``docs/reliability.md``).

    * ``setpoint_lost`` (setpoints older than ``setpoint_timeout``): level attitude with the
      yaw and thrust of the last good setpoint for ``hold_time``, then a descent at
      ``descent_rate`` closed on the odometry's vertical speed.
    * ``odometry_lost`` (odometry older than ``odometry_timeout``): no feedback is left, so
      every rotor turns at the speed giving ``open_loop_thrust_ratio`` of the weight for
      ``cut_after`` seconds, then the motors are cut.
    Fresh inputs end a failsafe.
    """

    def __init__(self, params: dict[str, Any] | None, mass: float, gravity: float, thrust_coefficient: float, rotor_speed_max: float) -> None:
        self.p = resolve(ATTITUDE_FAILSAFE_PARAMS, params, "failsafe")
        self.mass, self.gravity = mass, gravity
        w2 = self.p["open_loop_thrust_ratio"] * mass * gravity / (6.0 * thrust_coefficient)
        self.open_loop_speed = min(math.sqrt(w2), rotor_speed_max)
        self.mode = NOMINAL
        self.since_ns = 0
        self.last_good: AttitudeSetpoint | None = None

    def update(self, now_ns: int, odometry_age: float, setpoint_age: float) -> str:
        """The mode at ``now_ns`` from the inputs' ages (s); remembers when it changed."""
        if odometry_age > self.p["odometry_timeout"]:
            mode = "odometry_lost"
        elif setpoint_age > self.p["setpoint_timeout"] and self.last_good is not None:
            mode = "setpoint_lost"
        else:
            mode = NOMINAL
        if mode != self.mode:
            self.mode, self.since_ns = mode, now_ns
        return mode

    def elapsed(self, now_ns: int) -> float:
        """Seconds in the current mode."""
        return (now_ns - self.since_ns) / NS_PER_S

    def setpoint(self, now_ns: int, eta: np.ndarray, vz: float) -> AttitudeSetpoint:
        """``setpoint_lost``: level, yaw held; last thrust, then a descent at ``descent_rate``."""
        last = self.last_good
        if self.elapsed(now_ns) < self.p["hold_time"]:
            thrust = last.thrust
        else:
            c = max(0.5, math.cos(eta[0]) * math.cos(eta[1]))
            acc = self.p["descent_gain"] * (-self.p["descent_rate"] - vz)
            thrust = max(0.0, self.mass * (self.gravity + acc) / c)
        return AttitudeSetpoint(0.0, 0.0, last.yaw, thrust)

    def open_loop(self, now_ns: int) -> np.ndarray:
        """``odometry_lost``: equal rotor speeds, then zero after ``cut_after``."""
        speed = 0.0 if self.elapsed(now_ns) >= self.p["cut_after"] else self.open_loop_speed
        return np.full(6, speed)


class PositionFailsafe:
    """The position node's failsafe modes (``docs/reliability.md``).

    * ``reference_lost`` (reference older than ``reference_timeout``): hold the position
      measured when it was lost, at rest, with the last yaw.
    * ``odometry_lost`` (odometry older than ``odometry_timeout``): a level setpoint at the
      nominal hover thrust (the attitude loop, which has its own odometry timeout, decides
      what happens next).
    """

    def __init__(self, params: dict[str, Any] | None, mass: float, gravity: float) -> None:
        self.p = resolve(POSITION_FAILSAFE_PARAMS, params, "failsafe")
        self.hover = mass * gravity
        self.mode = NOMINAL
        self.since_ns = 0
        self.hold: PositionReference | None = None
        self.last_yaw = 0.0

    def update(self, now_ns: int, odometry_age: float, reference_age: float, position: np.ndarray | None) -> str:
        """The mode at ``now_ns`` from the inputs' ages (s)."""
        if odometry_age > self.p["odometry_timeout"]:
            mode = "odometry_lost"
        elif reference_age > self.p["reference_timeout"] and position is not None:
            mode = "reference_lost"
        else:
            mode = NOMINAL
        if mode != self.mode:
            self.mode, self.since_ns = mode, now_ns
            if mode == "reference_lost":
                self.hold = PositionReference(np.array(position, dtype=float), yaw=self.last_yaw)
        return mode

    def level(self) -> AttitudeSetpoint:
        """``odometry_lost``: level, last yaw, hover thrust."""
        return AttitudeSetpoint(0.0, 0.0, self.last_yaw, self.hover)
