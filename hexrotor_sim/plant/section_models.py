"""The paper's section models: the plants §4.2 and §4.3 read as having simulated.

The truthful plant (:class:`~hexrotor_sim.plant.dynamics.Plant`, ``plant: {model: rigid_body}``,
the default) flies the whole cascade on the 6-DOF rigid body. The paper reports §4.2
("Position Simulation") and §4.3 ("Attitude Simulation") as separate simulations; a reading
to test (``docs/scenarios.md``) is that each flew one loop on a model of its own:

``point_mass_ideal_attitude`` (§4.2)
    The position loop over an ideal attitude. The vehicle is a point mass whose attitude is,
    at every instant, the setpoint the position loop last sent (``command/attitude``) and
    whose thrust is ``command/thrust``: the commanded specific force reaches it through a
    50 Hz zero-order hold, with the attitude calculation's limits in it as the position node
    applied them (``limits.enabled: false`` in the parameters takes them out)::

        dp/dt = v,   dv/dt = T / m  R(q_d) e3 - g e3 + d_v(t)   (+ drag against the wind; d_v / m for a force)

    The rotor commands are taken (the graph and its lockstep are unchanged) and ignored.
    Odometry carries the held setpoint attitude and zero body rates.

``rotational_only`` (§4.3)
    The attitude loop on the rotational dynamics alone, eq. 6 as printed with the paper's
    R ~ I (``d eta / dt = omega``), the torques from the rotors through the allocation of
    eq. 37 (rotor limits, lag and faults as in the truthful plant), the position held::

        d eta/dt = omega,   I d omega/dt = tau - omega x I omega + I d_w(t)

    Odometry carries the held position, zero velocity, ``q(eta)`` (ZYX) and ``omega``.

Both integrate with the truthful plant's fixed-step RK4 and its disturbance grid; the kernels
take a leading batch axis like :func:`~hexrotor_sim.plant.dynamics.rk4_advance`, so the single
runner, the sim node and the batched runner share them.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from hexrotor_sim._jit import njit
from hexrotor_sim.plant.airframe import Airframe
from hexrotor_sim.plant.dynamics import Plant, rotor_wrench_step
from hexrotor_sim.plant.rotation import euler_to_quat, quat_to_euler

RIGID_BODY = "rigid_body"
POINT_MASS = "point_mass_ideal_attitude"
ROTATIONAL = "rotational_only"
#: Every plant model a scenario may select (``plant.model``).
MODELS = (RIGID_BODY, POINT_MASS, ROTATIONAL)


@njit
def point_mass_advance(state, thrust, phys, dist, h, n):  # noqa: ANN001, ANN201
    """Advance a batch of point masses ``n`` RK4 steps of ``h`` with the attitude and thrust held.

    ``state`` (B, 13) as the rigid body's: ``p, v`` are integrated, ``q`` (the held setpoint
    attitude) and the rates are left alone. ``thrust`` (B, 1), N. ``phys`` and ``dist`` as
    :func:`~hexrotor_sim.plant.dynamics.rk4_advance` takes them.
    """
    k = np.empty((4, 6))
    st = np.empty(6)
    for b in range(state.shape[0]):
        mass, g, drag, dv_scale = phys[b, 0], phys[b, 1], phys[b, 5], phys[b, 7]
        qx, qy, qz, qw = state[b, 6], state[b, 7], state[b, 8], state[b, 9]
        a = thrust[b, 0] / mass
        # third column of R(q) times T/m, as in the rigid body
        fx = a * 2.0 * (qx * qz + qw * qy)
        fy = a * 2.0 * (qy * qz - qw * qx)
        fz = a * (1.0 - 2.0 * (qx * qx + qy * qy)) - g
        for step in range(n):
            for stage in range(4):
                if stage == 0:
                    for i in range(6):
                        st[i] = state[b, i]
                else:
                    f = h if stage == 3 else 0.5 * h
                    for i in range(6):
                        st[i] = state[b, i] + f * k[stage - 1, i]
                jd = 2 * step + (0 if stage == 0 else (2 if stage == 3 else 1))
                vx, vy, vz = st[3], st[4], st[5]
                dvx, dvy, dvz = dv_scale * dist[b, 0, jd], dv_scale * dist[b, 1, jd], dv_scale * dist[b, 2, jd]
                if drag != 0.0:
                    dvx = dvx + drag * (dist[b, 6, jd] - vx)
                    dvy = dvy + drag * (dist[b, 7, jd] - vy)
                    dvz = dvz + drag * (dist[b, 8, jd] - vz)
                k[stage, 0], k[stage, 1], k[stage, 2] = vx, vy, vz
                k[stage, 3], k[stage, 4], k[stage, 5] = fx + dvx, fy + dvy, fz + dvz
            h6 = h / 6.0
            for i in range(6):
                state[b, i] = state[b, i] + h6 * (k[0, i] + 2.0 * k[1, i] + 2.0 * k[2, i] + k[3, i])


@njit
def rotational_advance(state, eta, rotor, command, efficiency, alloc, phys, dist, h, n):  # noqa: ANN001, ANN201
    """Advance a batch of eq.-6 rotational models (R ~ I) ``n`` RK4 steps of ``h`` with the rotor command held.

    ``eta`` (B, 3), roll/pitch/yaw, and the body rates ``state[:, 10:13]`` are integrated;
    ``state[:, 6:10]`` is set to ``q(eta)`` after every step, position and velocity are left
    alone. Rotors (lag, efficiency, allocation) as in :func:`~hexrotor_sim.plant.dynamics.rk4_advance`.
    """
    k = np.empty((4, 6))
    st = np.empty(6)
    sq = np.empty((3, 6))
    u = np.empty((3, 4))
    for b in range(state.shape[0]):
        ixx, iyy, izz, tau_m = phys[b, 2], phys[b, 3], phys[b, 4], phys[b, 6]
        e_half = math.exp(-0.5 * h / tau_m) if tau_m > 0.0 else 0.0
        e_full = math.exp(-h / tau_m) if tau_m > 0.0 else 0.0
        for step in range(n):
            rotor_wrench_step(b, rotor, command, efficiency, alloc, tau_m, e_half, e_full, sq, u)
            for stage in range(4):
                if stage == 0:
                    for i in range(3):
                        st[i] = eta[b, i]
                        st[3 + i] = state[b, 10 + i]
                else:
                    f = h if stage == 3 else 0.5 * h
                    for i in range(3):
                        st[i] = eta[b, i] + f * k[stage - 1, i]
                        st[3 + i] = state[b, 10 + i] + f * k[stage - 1, 3 + i]
                ju = 0 if stage == 0 else (2 if stage == 3 else 1)
                jd = 2 * step + ju
                wx, wy, wz = st[3], st[4], st[5]
                k[stage, 0], k[stage, 1], k[stage, 2] = wx, wy, wz  # R ~ I: d eta / dt = omega
                k[stage, 3] = (u[ju, 1] + (iyy - izz) * wy * wz) / ixx + dist[b, 3, jd]
                k[stage, 4] = (u[ju, 2] + (izz - ixx) * wz * wx) / iyy + dist[b, 4, jd]
                k[stage, 5] = (u[ju, 3] + (ixx - iyy) * wx * wy) / izz + dist[b, 5, jd]
            h6 = h / 6.0
            for i in range(3):
                eta[b, i] = eta[b, i] + h6 * (k[0, i] + 2.0 * k[1, i] + 2.0 * k[2, i] + k[3, i])
                state[b, 10 + i] = state[b, 10 + i] + h6 * (k[0, 3 + i] + 2.0 * k[1, 3 + i] + 2.0 * k[2, 3 + i] + k[3, 3 + i])
            state[b, 6], state[b, 7], state[b, 8], state[b, 9] = euler_to_quat(eta[b, 0], eta[b, 1], eta[b, 2])


def point_mass_kernel(state, rotor, command, efficiency, alloc, phys, dist, h, n, aux):  # noqa: ANN001, ANN201
    """:func:`point_mass_advance` behind the common kernel signature (``aux`` = held thrust, (B, 1))."""
    point_mass_advance(state, aux, phys, dist, h, n)


def rotational_kernel(state, rotor, command, efficiency, alloc, phys, dist, h, n, aux):  # noqa: ANN001, ANN201
    """:func:`rotational_advance` behind the common kernel signature (``aux`` = eta, (B, 3))."""
    rotational_advance(state, aux, rotor, command, efficiency, alloc, phys, dist, h, n)


class PointMassPlant(Plant):
    """``point_mass_ideal_attitude``: :class:`~hexrotor_sim.plant.dynamics.Plant`'s interface on a point mass (module docstring).

    :meth:`set_attitude_command` holds the attitude setpoint (quaternion) and thrust the
    position loop sent; the rotor commands are held too (as the plant's ``command``) but act
    on nothing.
    """

    model = POINT_MASS
    kernel = staticmethod(point_mass_kernel)
    uses_attitude_command = True

    def __init__(self, *args, **kwargs) -> None:  # noqa: ANN002, ANN003
        self._aux = np.zeros((1, 1))
        super().__init__(*args, **kwargs)
        if self.faults:
            raise ValueError("a point mass has no rotors to fail: plant model point_mass_ideal_attitude takes no faults")

    def reset(self, *args, **kwargs) -> None:  # noqa: ANN002, ANN003
        """As :meth:`Plant.reset`; the thrust starts at the weight, the body rates at zero (ideal attitude)."""
        super().reset(*args, **kwargs)
        self._s[0, 10:13] = 0.0
        self._aux[0, 0] = self.airframe.mass * self.airframe.gravity

    def set_attitude_command(self, quaternion: Sequence[float], thrust: float) -> None:
        """Hold this attitude ``[x y z w]`` (used as given) and collective thrust (N) from now on."""
        q = np.asarray(quaternion, dtype=float)
        if q.shape != (4,) or not np.isfinite(q).all() or not math.isfinite(thrust):
            raise ValueError(f"bad attitude command {quaternion}, {thrust}")
        self._s[0, 6:10] = q
        self._aux[0, 0] = float(thrust)


class RotationalPlant(Plant):
    """``rotational_only``: :class:`~hexrotor_sim.plant.dynamics.Plant`'s interface on eq. 6 with R ~ I, position held (module docstring)."""

    model = ROTATIONAL
    kernel = staticmethod(rotational_kernel)

    def __init__(self, *args, **kwargs) -> None:  # noqa: ANN002, ANN003
        self._aux = np.zeros((1, 3))
        super().__init__(*args, **kwargs)

    def reset(self, *args, **kwargs) -> None:  # noqa: ANN002, ANN003
        """As :meth:`Plant.reset`, with ``eta`` from the quaternion given and the velocity zero (position held)."""
        super().reset(*args, **kwargs)
        self._s[0, 3:6] = 0.0
        self._aux[0] = quat_to_euler(*self._s[0, 6:10])
        self._s[0, 6:10] = euler_to_quat(*self._aux[0])

    @property
    def eta(self) -> np.ndarray:
        """Roll, pitch, yaw (rad): the model's attitude state."""
        return self._aux[0].copy()


PLANTS: dict[str, type[Plant]] = {RIGID_BODY: Plant, POINT_MASS: PointMassPlant, ROTATIONAL: RotationalPlant}


def warm_up(model: str) -> None:
    """Load (or compile) a model's kernel now (the truthful plant's: :func:`~hexrotor_sim.plant.vehicle.warm_up_plant`)."""
    if model == RIGID_BODY:
        return
    plant = PLANTS[model](Airframe())
    plant.set_command(plant.command)
    plant.advance(1)
