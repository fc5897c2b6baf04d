"""The truth model: full nonlinear 6-DOF rigid body of the hexarotor.

State (13 floats, world frame ``world`` ENU, body frame ``base_link`` FLU)::

    p (3)  position in world, m
    v (3)  velocity in world, m/s
    q (4)  attitude quaternion [x, y, z, w], body -> world
    w (3)  angular velocity in body, rad/s

Equations (no small-angle shortcut, no R ~ I)::

    m dv/dt = R(q) [0, 0, T] - m g e3 + m d_v(t)        (d_v is an acceleration, m/s^2)
              + c_d (v_wind(t) - v)                     (linear drag against the wind, if set)

or, with ``disturbance_per_mass`` (eq. 2 as printed, d_v a force in N), ``+ d_v(t)`` in
place of ``+ m d_v(t)``.
    dq/dt   = 1/2 q (x) [w, 0]
    I dw/dt = tau - w x I w + I d_w(t)                  (d_w is an angular acceleration, rad/s^2)

with [T, tau] = M (eta * Omega^2) (eq. 37; eta the per-rotor efficiency, 1 when healthy).

Integration: classic RK4 with a fixed step (default 1 ms), rotor commands held constant over
the step (zero-order hold). With a motor time constant the rotor speed follows the exact
first-order response to the held command inside the step, evaluated at each RK4 stage.
The quaternion is renormalised after every step.

The integration is one kernel, :func:`rk4_advance`: scalar code over a leading batch axis,
compiled with numba, so one vehicle (the runner, the sim node) and a batch of vehicles (a
campaign) run the same arithmetic. :class:`Plant` is the one-vehicle wrapper: it owns the
state, the held command, the faults and the disturbance samples, and calls the kernel once
per stretch of steps.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from hexrotor_sim._jit import njit
from hexrotor_sim.plant.airframe import Airframe
from hexrotor_sim.plant.disturbances import SampledDisturbance

#: A disturbance source: time -> (d_v m/s^2 world, d_w rad/s^2 body, wind velocity m/s world).
DisturbanceFn = Callable[[float], tuple[tuple[float, float, float], tuple[float, float, float], tuple[float, float, float]]]


@dataclass
class RotorFault:
    """From ``time`` on, rotor ``rotor`` (1-based) delivers ``efficiency`` of its thrust and drag."""

    rotor: int
    time: float
    efficiency: float = 0.0


#: Columns of the per-vehicle physical parameters handed to :func:`rk4_advance`.
PHYS_COLUMNS = ("mass", "gravity", "ixx", "iyy", "izz", "drag_per_mass", "motor_time_constant", "linear_disturbance_scale")


@njit
def rotor_wrench_step(b, rotor, command, efficiency, alloc, tau_m, e_half, e_full, sq, u):  # noqa: ANN001, ANN201
    """One step of vehicle ``b``'s rotors: ``u`` (3, 4) = ``[T, tau]`` at the step's start, middle and end.

    Squared speeds at the three instants (with the exact first-order lag inside the step when
    ``tau_m > 0``; ``e_half``, ``e_full`` its decay over half and a whole step), times each
    rotor's efficiency, through the allocation matrix. ``rotor[b]`` is advanced to the step's
    end; ``sq`` (3, 6) is scratch. Shared by every plant model that has rotors.
    """
    for i in range(6):
        c = command[b, i]
        if tau_m > 0.0:
            w0 = rotor[b, i]
            wh = c + (w0 - c) * e_half
            wf = c + (w0 - c) * e_full
        else:
            w0 = wh = wf = c
        ei = efficiency[b, i]
        sq[0, i] = ei * w0 * w0
        sq[1, i] = ei * wh * wh
        sq[2, i] = ei * wf * wf
        rotor[b, i] = wf
    for j in range(3):
        for r in range(4):
            acc = 0.0
            for i in range(6):
                acc += alloc[b, r, i] * sq[j, i]
            u[j, r] = acc


@njit
def rk4_advance(state, rotor, command, efficiency, alloc, phys, dist, h, n):  # noqa: ANN001, ANN201
    """Advance every vehicle of a batch ``n`` RK4 steps of ``h`` with its command held.

    Parameters
    ----------
    state : ndarray, (B, 13)
        ``p, v, q [x y z w], w`` per vehicle, updated in place.
    rotor : ndarray, (B, 6)
        Rotor speeds, rad/s, updated in place (they follow ``command`` with the motor lag).
    command : ndarray, (B, 6)
        Held rotor speed commands, rad/s.
    efficiency : ndarray, (B, 6)
        Per-rotor thrust/drag efficiency.
    alloc : ndarray, (B, 4, 6)
        Allocation matrix M of each vehicle.
    phys : ndarray, (B, 8)
        :data:`PHYS_COLUMNS` per vehicle (``linear_disturbance_scale`` multiplies ``d_v``: 1, or 1/m for a force).
    dist : ndarray, (B, 9, 2 n + 1)
        ``d_v, d_w, wind`` (component-major) on the half-step grid from the first step's start.
    h : float
        Step, s.
    n : int
        Number of steps.
    """
    nb = state.shape[0]
    k = np.empty((4, 13))
    st = np.empty(13)
    sq = np.empty((3, 6))
    u = np.empty((3, 4))
    for b in range(nb):
        mass, g, ixx, iyy, izz, drag, tau_m = phys[b, 0], phys[b, 1], phys[b, 2], phys[b, 3], phys[b, 4], phys[b, 5], phys[b, 6]
        dv_scale = phys[b, 7]
        e_half = math.exp(-0.5 * h / tau_m) if tau_m > 0.0 else 0.0
        e_full = math.exp(-h / tau_m) if tau_m > 0.0 else 0.0
        for step in range(n):
            rotor_wrench_step(b, rotor, command, efficiency, alloc, tau_m, e_half, e_full, sq, u)
            for stage in range(4):
                # stage input: k1 at s, k2 at s + h/2 k1, k3 at s + h/2 k2, k4 at s + h k3
                if stage == 0:
                    for i in range(13):
                        st[i] = state[b, i]
                else:
                    f = h if stage == 3 else 0.5 * h
                    for i in range(13):
                        st[i] = state[b, i] + f * k[stage - 1, i]
                ju = 0 if stage == 0 else (2 if stage == 3 else 1)
                jd = 2 * step + ju
                vx, vy, vz = st[3], st[4], st[5]
                qx, qy, qz, qw = st[6], st[7], st[8], st[9]
                wx, wy, wz = st[10], st[11], st[12]
                dvx, dvy, dvz = dv_scale * dist[b, 0, jd], dv_scale * dist[b, 1, jd], dv_scale * dist[b, 2, jd]
                if drag != 0.0:
                    dvx = dvx + drag * (dist[b, 6, jd] - vx)
                    dvy = dvy + drag * (dist[b, 7, jd] - vy)
                    dvz = dvz + drag * (dist[b, 8, jd] - vz)
                a = u[ju, 0] / mass
                k[stage, 0] = vx
                k[stage, 1] = vy
                k[stage, 2] = vz
                # third column of R(q) times T/m (k indexed, not a view of its row: a view per stage is a reference count)
                k[stage, 3] = a * 2.0 * (qx * qz + qw * qy) + dvx
                k[stage, 4] = a * 2.0 * (qy * qz - qw * qx) + dvy
                k[stage, 5] = a * (1.0 - 2.0 * (qx * qx + qy * qy)) - g + dvz
                k[stage, 6] = 0.5 * (qw * wx + qy * wz - qz * wy)
                k[stage, 7] = 0.5 * (qw * wy + qz * wx - qx * wz)
                k[stage, 8] = 0.5 * (qw * wz + qx * wy - qy * wx)
                k[stage, 9] = -0.5 * (qx * wx + qy * wy + qz * wz)
                k[stage, 10] = (u[ju, 1] + (iyy - izz) * wy * wz) / ixx + dist[b, 3, jd]
                k[stage, 11] = (u[ju, 2] + (izz - ixx) * wz * wx) / iyy + dist[b, 4, jd]
                k[stage, 12] = (u[ju, 3] + (ixx - iyy) * wx * wy) / izz + dist[b, 5, jd]
            h6 = h / 6.0
            for i in range(13):
                state[b, i] = state[b, i] + h6 * (k[0, i] + 2.0 * k[1, i] + 2.0 * k[2, i] + k[3, i])
            qn = 1.0 / math.sqrt(state[b, 6] ** 2 + state[b, 7] ** 2 + state[b, 8] ** 2 + state[b, 9] ** 2)
            for i in range(6, 10):
                state[b, i] *= qn


def fault_step(time: float, dt: float) -> int:
    """Steps from the start after which a fault at ``time`` (s, from the start) is in effect: ``time <= steps * dt + 1e-12``."""
    m = max(0, math.ceil((time - 1e-12) / dt) - 1)
    while not time <= m * dt + 1e-12:
        m += 1
    return m


@njit
def _clamp_into(x, lo, hi, out):  # noqa: ANN001, ANN201
    """``out = clip(x, lo, hi)`` when every element is finite (True); leaves ``out`` alone otherwise (False)."""
    for i in range(x.shape[0]):
        if not math.isfinite(x[i]):
            return False
    for i in range(x.shape[0]):
        out[i] = min(max(x[i], lo), hi)
    return True


class Plant:
    """Fixed-step RK4 simulator of the hexarotor rigid body.

    Parameters
    ----------
    airframe : Airframe
        The *true* vehicle (may differ from the controllers' nominal model).
    dt : float
        Integration step, s (default 1 ms).
    disturbance : callable, optional
        ``t -> (d_v, d_w, wind)``; see :data:`DisturbanceFn`. A :class:`SampledDisturbance`
        is read block-wise from its grid (fast); any other callable is called per stage.
    motor_time_constant : float
        First-order rotor lag, s; 0 means the rotor speed equals the command.
    drag_coefficient : float
        Linear drag against the wind, N s/m: adds ``c / m (v_wind - v)`` to the acceleration.
    disturbance_per_mass : bool
        Eq. 2 as printed: ``d_v`` is a force (N) and the plant adds ``d_v / m``; False (the
        default) adds ``d_v`` as an acceleration (m/s^2).
    faults : sequence of RotorFault
        Rotor failures or efficiency losses.

    This is the scenarios' default ``plant.model``, ``rigid_body``; the paper's section models
    (:mod:`hexrotor_sim.plant.section_models`) are subclasses that swap :meth:`kernel`.
    """

    model = "rigid_body"
    #: whether the plant takes the attitude setpoint (``set_attitude_command``) besides the rotors
    uses_attitude_command = False
    #: a model's extra state (batch-shaped), handed to :meth:`kernel`; none for the rigid body
    _aux: np.ndarray | None = None

    @staticmethod
    def kernel(state, rotor, command, efficiency, alloc, phys, dist, h, n, aux):  # noqa: ANN001, ANN205
        """Advance a batch ``n`` steps: the model's integration kernel (here :func:`rk4_advance`; ``aux`` unused)."""
        rk4_advance(state, rotor, command, efficiency, alloc, phys, dist, h, n)

    def __init__(
        self,
        airframe: Airframe,
        dt: float = 1e-3,
        disturbance: DisturbanceFn | None = None,
        motor_time_constant: float = 0.0,
        faults: Sequence[RotorFault] = (),
        drag_coefficient: float = 0.0,
        disturbance_per_mass: bool = False,
    ) -> None:
        if not (0.0 < dt <= 4e-3):
            raise ValueError(f"dt must be in (0, 4 ms], got {dt}")
        if motor_time_constant < 0:
            raise ValueError("motor_time_constant must be >= 0")
        self.airframe = airframe
        self.dt = float(dt)
        self.disturbance = disturbance
        self.motor_time_constant = float(motor_time_constant)
        self.faults = sorted(faults, key=lambda f: f.time)
        ixx, iyy, izz = airframe.inertia
        dv_scale = 1.0 / airframe.mass if disturbance_per_mass else 1.0
        self._phys = np.array([[airframe.mass, airframe.gravity, ixx, iyy, izz, float(drag_coefficient) / airframe.mass, self.motor_time_constant, dv_scale]])
        self._alloc = np.ascontiguousarray(airframe.allocation_matrix, dtype=float)[None]
        self._s = np.zeros((1, 13))
        self._rotor = np.zeros((1, 6))
        self._cmd = np.zeros((1, 6))
        self._eff = np.ones((1, 6))
        self._zero_dist: np.ndarray | None = None
        self.reset()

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
        q = np.asarray(quaternion, dtype=float)
        parts = (np.asarray(position, float), np.asarray(velocity, float), q / math.sqrt(float(q @ q)), np.asarray(angular_velocity, float))
        self._s[0] = np.concatenate(parts)
        self._rotor[0] = self.airframe.hover_speed if rotor_speed is None else np.asarray(rotor_speed, dtype=float)
        self._cmd[0] = self._rotor[0]
        self.t = self._t0 = float(t)
        self.steps = 0
        self._eff[0] = 1.0
        d, j0 = self.disturbance, self._t0 / (0.5 * self.dt)
        on_grid = isinstance(d, SampledDisturbance) and len(d.functions) == 3 and abs(d.half - 0.5 * self.dt) < 1e-15 and abs(j0 - round(j0)) < 1e-6
        self._grid_j0 = int(round(j0)) if on_grid else None
        self._apply_faults()

    def set_command(self, rotor_speed: Sequence[float]) -> None:
        """Hold these rotor speed commands (rad/s) from now on; clamped to the rotor's range."""
        cmd = np.asarray(rotor_speed, dtype=float)
        if cmd.shape != (6,):
            raise ValueError("need six rotor speeds")
        if not _clamp_into(cmd, self.airframe.rotor_speed_min, self.airframe.rotor_speed_max, self._cmd[0]):
            raise ValueError(f"non-finite rotor speed command {cmd}")

    # ----------------------------------------------------------------- state
    @property
    def state(self) -> np.ndarray:
        """The 13-state ``p, v, q, w`` (a view: it changes as the plant steps)."""
        return self._s[0]

    @property
    def command(self) -> np.ndarray:
        """The held rotor speed command, rad/s."""
        return self._cmd[0]

    @property
    def rotor_speed(self) -> np.ndarray:
        """Rotor speeds now, rad/s (behind the command by the motor lag)."""
        return self._rotor[0]

    @property
    def efficiency(self) -> np.ndarray:
        """Per-rotor thrust efficiency now (0 = failed)."""
        return self._eff[0]

    # ---------------------------------------------------------------- dynamics
    def _disturbance_grid(self, n: int) -> np.ndarray:
        """``d_v, d_w, wind`` at the 2n+1 half-step instants of the next n steps, shape (1, 9, 2n+1)."""
        d = self.disturbance
        if d is None:
            if self._zero_dist is None or self._zero_dist.shape[2] < 2 * n + 2:
                self._zero_dist = np.zeros((1, 9, 2 * n + 2))
            # a slice, as the sampled grid's is: the kernel sees one array layout, so the one
            # compiled version warm_up_plant loads is the one every flight uses
            return self._zero_dist[:, :, : 2 * n + 1]
        if self._grid_j0 is not None:  # the stage instants are grid points of the sampled disturbance
            return d.grid(self._grid_j0 + 2 * self.steps, 2 * n + 1)[None]
        half = 0.5 * self.dt
        times = self.t + half * np.arange(2 * n + 1)
        return np.ascontiguousarray(np.array([[np.concatenate([np.asarray(c, dtype=float) for c in d(float(t))]) for t in times]]).transpose(0, 2, 1))

    def _apply_faults(self) -> None:
        for f in self.faults:
            if f.time <= self.t + 1e-12:
                self._eff[0, f.rotor - 1] = f.efficiency

    def _steps_to_next_fault(self) -> int | None:
        """Steps until a fault not yet in effect takes effect, or None."""
        for f in self.faults:
            if f.time > self.t + 1e-12:
                return max(1, fault_step(f.time - self._t0, self.dt) - self.steps)
        return None

    def advance(self, n: int = 1) -> None:
        """Advance ``n`` fixed steps with RK4 and the command held (zero-order hold)."""
        while n > 0:
            m = n
            if self.faults:
                nf = self._steps_to_next_fault()
                if nf is not None:
                    m = min(m, nf)
            self.kernel(self._s, self._rotor, self._cmd, self._eff, self._alloc, self._phys, self._disturbance_grid(m), self.dt, m, self._aux)
            self.steps += m
            self.t = self._t0 + self.steps * self.dt  # no accumulated round-off in time
            n -= m
            if self.faults:
                self._apply_faults()

    def step(self) -> None:
        """Advance one fixed step ``dt``."""
        self.advance(1)

    # ----------------------------------------------------------------- access
    @property
    def position(self) -> np.ndarray:
        """Position in ``world``, m."""
        return self._s[0, 0:3].copy()

    @property
    def velocity(self) -> np.ndarray:
        """Velocity in ``world``, m/s."""
        return self._s[0, 3:6].copy()

    @property
    def quaternion(self) -> np.ndarray:
        """Attitude quaternion ``[x, y, z, w]``, body -> world."""
        return self._s[0, 6:10].copy()

    @property
    def angular_velocity(self) -> np.ndarray:
        """Angular velocity in ``base_link``, rad/s."""
        return self._s[0, 10:13].copy()

    def angular_momentum_world(self) -> np.ndarray:
        """Angular momentum R I w in ``world`` (for conservation tests), kg m^2/s."""
        from hexrotor_sim.plant.rotation import rotate

        ixx, iyy, izz = self.airframe.inertia
        wx, wy, wz = self.state[10:13]
        return np.array(rotate(tuple(self.state[6:10]), (ixx * wx, iyy * wy, izz * wz)))
