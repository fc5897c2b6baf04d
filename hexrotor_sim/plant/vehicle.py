"""A scenario's vehicle advanced tick by tick: the one stepping logic of the runner and the sim node.

A *tick* is one attitude period. At tick ``k`` (time ``k / attitude_rate``) the vehicle
gives its odometry sample (with the scenario's noise, drawn once per tick), takes a rotor
command and integrates the plant over the period with the command held.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from functools import lru_cache

import numpy as np

from hexrotor_sim.plant.airframe import Airframe
from hexrotor_sim.plant.disturbances import SampledDisturbance
from hexrotor_sim.plant.dynamics import Plant, RotorFault
from hexrotor_sim.plant.health import DIVERGENCE_ERROR, health, reason
from hexrotor_sim.plant.odometry import add_noise
from hexrotor_sim.plant.rotation import euler_to_quat
from hexrotor_sim.plant.section_models import PLANTS
from hexrotor_sim.plant.turbulence import W20, DrydenTurbulence, low_altitude
from hexrotor_sim.scenarios.schema import Scenario


@lru_cache(maxsize=1)
def nominal_airframe() -> Airframe:
    """The controllers' model of the vehicle (paper Table 2; one frozen instance)."""
    return Airframe()


def true_airframe(sc: Scenario) -> Airframe:
    """The plant's vehicle: nominal with the scenario's parameter errors."""
    v = sc.vehicle
    af = nominal_airframe().scaled(v.mass_scale, tuple(v.inertia_scale))
    if (v.thrust_coefficient_scale, v.moment_coefficient_scale, v.arm_length_scale) != (1.0, 1.0, 1.0):
        af = replace(
            af,
            thrust_coefficient=af.thrust_coefficient * v.thrust_coefficient_scale,
            moment_coefficient=af.moment_coefficient * v.moment_coefficient_scale,
            arm_length=af.arm_length * v.arm_length_scale,
        )
    if v.rotor_speed_max is not None:
        af = replace(af, rotor_speed_max=v.rotor_speed_max)
    return af


def known_efficiency(sc: Scenario, t: float) -> list[float] | None:
    """Rotor efficiencies the mixer is told of at ``t``, or None when it is not told.

    Fault detection is an oracle: when the scenario's ``allocation.reallocate`` is set, the
    mixer learns each fault ``allocation.detection_delay`` seconds after it happens. The
    runner and the attitude node both call this, so they re-allocate on the same tick.
    """
    if not sc.allocation.reallocate or not sc.faults:
        return None
    eff = [1.0] * 6
    for f in sc.faults:
        if f.time + sc.allocation.detection_delay <= t + 1e-12:
            eff[f.rotor - 1] = f.efficiency
    return eff


def turbulence(sc: Scenario, dt: float) -> DrydenTurbulence | None:
    """The scenario's Dryden turbulence on the plant's half-step grid, or None."""
    d = sc.wind.dryden
    if d is None:
        return None
    w20 = W20[d.intensity] if d.intensity is not None else (d.w20 or 0.0)
    sigma, length = low_altitude(w20, d.altitude)
    sigma, length = tuple(d.sigma or sigma), tuple(d.length_scale or length)
    return DrydenTurbulence(sigma, length, d.airspeed, d.heading, d.seed, 0.5 * dt)


def warm_up_plant() -> None:
    """Load (or compile) the plant's numba kernels now (about 0.1 s, otherwise lost in a wall-clock flight's first tick)."""
    plant = Plant(nominal_airframe())
    plant.set_command(plant.command)
    plant.advance(1)


class SimulatedVehicle:
    """Plant + odometry sampling of one scenario, stepped one attitude period at a time.

    Parameters
    ----------
    sc : Scenario
        What to simulate.
    attitude_rate : float
        Ticks per second, Hz.
    dt : float
        Plant step, s; must divide the tick period.
    divergence_error : float
        Distance (m) from ``reference_position`` beyond which :meth:`health` reports divergence.
    """

    def __init__(self, sc: Scenario, attitude_rate: float, dt: float = 1e-3, divergence_error: float = DIVERGENCE_ERROR) -> None:
        c = sc.compile()
        self.scenario = sc
        self.plant = PLANTS[sc.plant.model](
            true_airframe(sc),
            dt=dt,
            disturbance=SampledDisturbance(c.acceleration, c.angular_acceleration, c.wind, dt=dt, turbulence=turbulence(sc, dt)),
            motor_time_constant=sc.vehicle.motor_time_constant,
            faults=[RotorFault(f.rotor, f.time, f.efficiency) for f in sc.faults],
            drag_coefficient=c.drag_coefficient,
            disturbance_per_mass=sc.disturbance.divide_by_mass,
        )
        ini = sc.initial_state
        self.plant.reset(ini.position, ini.velocity, euler_to_quat(*ini.attitude), ini.angular_velocity)
        self.period = 1.0 / attitude_rate
        self.sub = round(self.period / dt)
        if self.sub < 1 or abs(self.sub * dt - self.period) > 1e-12:
            raise ValueError(f"plant step {dt} does not divide the attitude period {self.period}")
        self.period_ns = round(self.period * 1e9)
        self.ticks = int(round(sc.duration / self.period))
        self.tick = 0
        self.divergence_error = divergence_error
        n = sc.odometry_noise
        self._std = (n.position, n.velocity, n.attitude, n.angular_velocity)
        self._std_row = np.array([self._std], dtype=float)
        self.noisy = any(s > 0 for s in self._std)
        self._rng = np.random.default_rng(n.seed)
        self._sample: tuple | None = None
        self._code = np.zeros(1, dtype=np.int64)  # the health check's

    @property
    def t(self) -> float:
        """Time of the current tick, s."""
        return self.tick * self.period

    @property
    def stamp_ns(self) -> int:
        """Time of the current tick, integer ns (message stamps)."""
        return self.tick * self.period_ns

    @property
    def done(self) -> bool:
        """True once every tick of the scenario has been simulated."""
        return self.tick >= self.ticks

    def truth(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """True position, velocity (world), quaternion [x y z w] and body rates."""
        s = self.plant.state.copy()
        return s[0:3], s[3:6], s[6:10], s[10:13]

    def measure(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Odometry sample of this tick: position, velocity (world), quaternion, body rates.

        Noise is drawn once per tick, so asking again in the same tick gives the same sample.
        Attitude noise is a small rotation about a random axis (std in rad per axis).
        """
        if self._sample is None:
            s = self.plant._s.copy()
            if self.noisy:
                add_noise(s, self._std_row, self._rng.standard_normal((1, 1, 12)), 0)
            s = s[0]
            self._sample = (s[0:3], s[3:6], s[6:10], s[10:13])
        return self._sample

    def measure_values(self) -> tuple[list[float], list[float], list[float], list[float]]:
        """:meth:`measure` as lists of floats (what the sim node packs into its odometry, every tick)."""
        if not self.noisy:  # the true state: read once, no arrays in between
            s = self.plant.state.tolist()
            return s[0:3], s[3:6], s[6:10], s[10:13]
        p, v, q, w = self.measure()
        return p.tolist(), v.tolist(), q.tolist(), w.tolist()

    @property
    def uses_attitude_command(self) -> bool:
        """True when the plant model takes the attitude setpoint and thrust (the ideal-attitude point mass)."""
        return self.plant.uses_attitude_command

    def apply(self, rotor_speed: np.ndarray, attitude: tuple[Sequence[float], float] | None = None) -> None:
        """Hold this command over the current tick and advance to the next tick.

        ``attitude`` = (quaternion ``[x y z w]``, thrust N): the setpoint a plant model that
        takes it (:attr:`uses_attitude_command`) holds from this tick on; None keeps the last.
        """
        if attitude is not None and self.plant.uses_attitude_command:
            self.plant.set_attitude_command(*attitude)
        self.plant.set_command(rotor_speed)
        self.plant.advance(self.sub)
        self.tick += 1
        self._sample = None

    def known_efficiency(self, t: float) -> list[float] | None:
        """Rotor efficiencies the mixer is told of at ``t`` (see :func:`known_efficiency`)."""
        return known_efficiency(self.scenario, t)

    def health(self, reference_position: np.ndarray | None) -> str | None:
        """None while the flight is sane, else the reason it is not (:func:`~hexrotor_sim.plant.health.health`)."""
        check = reference_position is not None
        rx, ry, rz = np.asarray(reference_position, dtype=float).tolist() if check else (0.0, 0.0, 0.0)
        health(self.plant._s, rx, ry, rz, check, self.divergence_error, self._code)
        code = self._code[0]
        return reason(code, self.divergence_error) if code else None
