"""Small typed records passed between the loops (no ROS types here)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


def _z() -> np.ndarray:
    return np.zeros(3)


@dataclass
class PositionReference:
    """Position setpoint with its derivatives, world frame (SI)."""

    position: np.ndarray = field(default_factory=_z)
    velocity: np.ndarray = field(default_factory=_z)
    acceleration: np.ndarray = field(default_factory=_z)
    yaw: float = 0.0
    yaw_rate: float = 0.0


@dataclass
class AttitudeSetpoint:
    """Output of the position loop after the attitude calculation (eqs. 21-28)."""

    roll: float
    pitch: float
    yaw: float
    thrust: float  # N
    saturated: bool = False
    force: np.ndarray = field(default_factory=_z)  # specific force actually commanded, m/s^2
