"""X-hexarotor airframe: physical parameters and the allocation matrix from geometry.

This module is the single definition of the vehicle. The plant uses it for the forward
map (rotor speeds -> thrust and torques) and the controllers use it (through
:mod:`hexrotor_control.laws.mixer`) for the inverse map.

Frames: body frame ``base_link`` is FLU (x forward, y left, z up), REP 103.

Rotor layout (paper Fig. 2 / Table 1), angles measured from +x towards +y:

======  =========  =====================  ==============
rotor   azimuth    position               spin (from above)
======  =========  =====================  ==============
1       +30 deg    front-left             counter-clockwise
2       -30 deg    front-right            clockwise
3       -90 deg    right (-y axis)        counter-clockwise
4       -150 deg   rear-right             clockwise
5       +150 deg   rear-left              counter-clockwise
6       +90 deg    left (+y axis)         clockwise
======  =========  =====================  ==============

Signs, derived from tau = sum(r_i x F_i) + reaction torques with F_i = Ct w_i^2 e_z:

* roll  tau_x = +Ct * y_i * w_i^2  ->  +l Ct sin30 for 1, 5; -l Ct sin30 for 2, 4;
  -l Ct for 3; +l Ct for 6. This matches the sign pattern of the paper's Table 1 roll row.
* pitch tau_y = -Ct * x_i * w_i^2  ->  -l Ct cos30 for 1, 2; +l Ct cos30 for 4, 5; 0 for
  3, 6. (Front rotors lift the nose, which is a negative rotation about +y in FLU; the
  paper's eq. 37 prints the magnitudes, its sign convention is not recoverable.)
* yaw   tau_z = -Cm w_i^2 for a counter-clockwise rotor (its drag torque on the body is
  clockwise seen from above) and +Cm w_i^2 for a clockwise rotor: -Cm for 1, 3, 5 and +Cm
  for 2, 4, 6.

Units (paper Table 2 prints N/rpm^2; that would give a hover speed of ~140 rpm, which no
propeller of this size produces, so the coefficients are read per (rad/s)^2):
``thrust_coefficient`` Ct in N/(rad/s)^2, ``moment_coefficient`` Cm in N*m/(rad/s)^2.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

#: Rotor azimuths in degrees from +x towards +y, rotors 1..6.
ROTOR_AZIMUTH_DEG: tuple[float, ...] = (30.0, -30.0, -90.0, -150.0, 150.0, 90.0)
#: Spin direction seen from above: +1 counter-clockwise, -1 clockwise, rotors 1..6.
ROTOR_SPIN: tuple[int, ...] = (1, -1, 1, -1, 1, -1)

GRAVITY = 9.8  # m/s^2, paper Table 2


@dataclass(frozen=True)
class Airframe:
    """Physical parameters of the X-hexarotor (paper Table 2 by default).

    Parameters
    ----------
    mass : float
        Vehicle mass, kg.
    arm_length : float
        Distance from the centre of mass to each rotor axis, m.
    inertia : tuple of float
        Principal moments of inertia (Ixx, Iyy, Izz), kg*m^2.
    thrust_coefficient : float
        Ct, rotor thrust per squared speed, N/(rad/s)^2.
    moment_coefficient : float
        Cm, rotor drag torque per squared speed, N*m/(rad/s)^2.
    rotor_speed_min : float
        Lowest commandable rotor speed, rad/s.
    rotor_speed_max : float
        Highest rotor speed, rad/s (default gives a thrust-to-weight ratio of ~2.5).
    gravity : float
        Gravitational acceleration, m/s^2.
    """

    mass: float = 1.298
    arm_length: float = 0.153
    inertia: tuple[float, float, float] = (0.035, 0.035, 0.06)
    thrust_coefficient: float = 1.1e-4
    moment_coefficient: float = 3.5e-6
    rotor_speed_min: float = 0.0
    rotor_speed_max: float = 220.0
    gravity: float = GRAVITY
    _alloc: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        checks = {
            "mass": self.mass > 0,
            "arm_length": self.arm_length > 0,
            "inertia": len(self.inertia) == 3 and all(i > 0 for i in self.inertia),
            "thrust_coefficient": self.thrust_coefficient > 0,
            "moment_coefficient": self.moment_coefficient > 0,
            "rotor_speed_min": 0 <= self.rotor_speed_min < self.rotor_speed_max,
            "rotor_speed_max": np.isfinite(self.rotor_speed_max),
            "gravity": self.gravity > 0,
        }
        bad = [k for k, ok in checks.items() if not ok]
        if bad:
            raise ValueError(f"invalid airframe parameter(s): {', '.join(bad)}")
        object.__setattr__(self, "_alloc", _allocation(self))

    @property
    def allocation_matrix(self) -> np.ndarray:
        """The 4x6 matrix M of eq. 37: ``[T, tau_x, tau_y, tau_z] = M @ w**2``."""
        return self._alloc

    @property
    def rotor_positions(self) -> np.ndarray:
        """Rotor hub positions in ``base_link``, shape (6, 3), m."""
        az = np.deg2rad(ROTOR_AZIMUTH_DEG)
        return self.arm_length * np.column_stack([np.cos(az), np.sin(az), np.zeros(6)])

    @property
    def hover_speed(self) -> float:
        """Rotor speed at which six equal rotors carry the weight, rad/s."""
        return float(np.sqrt(self.mass * self.gravity / (6.0 * self.thrust_coefficient)))

    @property
    def max_thrust(self) -> float:
        """Collective thrust with every rotor at ``rotor_speed_max``, N."""
        return 6.0 * self.thrust_coefficient * self.rotor_speed_max**2

    def scaled(self, mass_scale: float = 1.0, inertia_scale: tuple[float, float, float] = (1.0, 1.0, 1.0)) -> Airframe:
        """A copy with mass and inertia multiplied (for plant/model mismatch studies)."""
        inertia = tuple(float(i * s) for i, s in zip(self.inertia, inertia_scale))
        return replace(self, mass=self.mass * mass_scale, inertia=inertia)


def _allocation(af: Airframe) -> np.ndarray:
    """Build M from geometry: thrust row, r x F for roll/pitch, reaction torque for yaw."""
    r = af.rotor_positions
    ct, cm = af.thrust_coefficient, af.moment_coefficient
    m = np.empty((4, 6))
    m[0] = ct
    # tau = r x (0, 0, Ct w^2): x-component  y*F, y-component -x*F
    m[1] = ct * r[:, 1]
    m[2] = -ct * r[:, 0]
    m[3] = -cm * np.asarray(ROTOR_SPIN, dtype=float)
    return m
