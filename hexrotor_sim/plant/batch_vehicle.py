"""Many scenarios' vehicles stacked along a batch axis, stepped one attitude period at a time (the batched runner's plant and odometry)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from hexrotor_sim.plant.disturbances import fill_many
from hexrotor_sim.plant.dynamics import fault_step
from hexrotor_sim.plant.health import DIVERGENCE_ERROR, health, reason
from hexrotor_sim.plant.odometry import add_noise
from hexrotor_sim.plant.vehicle import SimulatedVehicle
from hexrotor_sim.scenarios.schema import Scenario, ScenarioError


class BatchVehicle:
    """The plants and odometry of many scenarios, stepped one attitude period at a time.

    Built from one :class:`~hexrotor_sim.plant.vehicle.SimulatedVehicle` per scenario (the one
    definition of a scenario's plant, initial state, disturbances and noise), whose state is
    then stacked along a batch axis.
    """

    def __init__(
        self, scenarios: Sequence[Scenario], attitude_rate: float, dt: float = 1e-3, divergence_error: float = DIVERGENCE_ERROR, block: int = 512
    ) -> None:
        self.vehicles = [SimulatedVehicle(sc, attitude_rate, dt, divergence_error) for sc in scenarios]
        v0 = self.vehicles[0]
        if any(v.ticks != v0.ticks for v in self.vehicles):
            raise ScenarioError("a batch needs scenarios of one duration")
        plants = [v.plant for v in self.vehicles]
        if any(p._grid_j0 != 0 for p in plants if p.disturbance is not None):
            raise ScenarioError("a batch needs disturbances sampled on the plant's grid from t = 0")
        self.n = len(plants)
        self.dt, self.sub, self.period, self.ticks = dt, v0.sub, v0.period, v0.ticks
        self.period_ns = v0.period_ns
        self.divergence_error = divergence_error
        self.state = np.concatenate([p._s for p in plants])
        self.rotor = np.concatenate([p._rotor for p in plants])
        self.command = np.concatenate([p._cmd for p in plants])
        self.efficiency = np.concatenate([p._eff for p in plants])
        self.alloc = np.concatenate([p._alloc for p in plants])
        self.phys = np.concatenate([p._phys for p in plants])
        if any(p.model != plants[0].model for p in plants):
            raise ScenarioError("a batch needs scenarios of one plant model")
        self.kernel = type(plants[0]).kernel  # the plant model's integration kernel (batch-shaped)
        self.uses_attitude_command = plants[0].uses_attitude_command
        self.aux = None if plants[0]._aux is None else np.concatenate([p._aux for p in plants])
        self.lo = np.array([[p.airframe.rotor_speed_min] for p in plants])
        self.hi = np.array([[p.airframe.rotor_speed_max] for p in plants])
        self.tick = 0
        # faults: (step from which it acts, sample, rotor index, efficiency), in time order
        self._faults = sorted((fault_step(f.time, dt), b, f.rotor - 1, f.efficiency) for b, p in enumerate(plants) for f in p.faults if f.time > 1e-12)
        # disturbances: one (B, 9, block) buffer of the half-step grid, refilled block by block
        self._dist = [p.disturbance for p in plants]
        self._block = max(block, 2 * self.sub + 1)
        self._buf = np.zeros((self.n, 9, self._block))
        self._buf_start = None
        # odometry noise: each noisy sample's generator, drawn ahead in blocks (same stream as tick by tick)
        self._noisy = [b for b, v in enumerate(self.vehicles) if v.noisy]
        self._std = np.array([v._std for v in self.vehicles])
        self._noise = np.zeros((self.n, 0, 12))
        self._noise_start = 0

    @property
    def t(self) -> float:
        """Time of the current tick, s."""
        return self.tick * self.period

    def _grid(self, j: int, n: int) -> np.ndarray:
        if self._buf_start is None or not (self._buf_start <= j and j + n <= self._buf_start + self._block):
            self._buf_start = j
            rows = [b for b, d in enumerate(self._dist) if d is not None]  # a sample without disturbances keeps its zeros
            if rows:
                fill_many([self._dist[b] for b in rows], j, self._buf, rows)
        return self._buf[:, :, j - self._buf_start : j - self._buf_start + n]

    def _noise_rows(self) -> tuple[np.ndarray, int]:
        """The drawn-ahead normals (B, block, 12) and this tick's index in them."""
        k = self.tick - self._noise_start
        if k >= self._noise.shape[1]:
            block = 1024
            if self._noise.shape[1] != block:
                self._noise = np.zeros((self.n, block, 12))  # a noiseless sample's rows stay 0
            for b in self._noisy:
                self.vehicles[b]._rng.standard_normal(out=self._noise[b])
            self._noise_start, k = self.tick, 0
        return self._noise, k

    def measure(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Odometry of this tick, (B, 3), (B, 3), (B, 4), (B, 3): truth plus each sample's noise."""
        s = self.state.copy()
        if self._noisy:
            add_noise(s, self._std, *self._noise_rows())  # a noiseless sample has std 0: unchanged
        return s[:, 0:3], s[:, 3:6], s[:, 6:10], s[:, 10:13]

    def apply(self, rotor_speed: np.ndarray, attitude: tuple[np.ndarray, np.ndarray] | None = None) -> None:
        """Hold these commands (B, 6) over the tick (clamped to each rotor's range) and advance to the next tick.

        ``attitude`` = (quaternions (B, 4), thrusts (B,)): held by a plant model that takes
        the setpoint (the ideal-attitude point mass), as :meth:`SimulatedVehicle.apply` does.
        """
        if attitude is not None and self.uses_attitude_command:
            self.state[:, 6:10] = attitude[0]
            self.aux[:, 0] = attitude[1]
        np.minimum(np.maximum(rotor_speed, self.lo), self.hi, out=self.command)
        first, last = self.tick * self.sub, (self.tick + 1) * self.sub
        a = first
        while a < last:
            b = last
            while self._faults and self._faults[0][0] <= a:
                _, row, rotor, eff = self._faults.pop(0)
                self.efficiency[row, rotor] = eff
            if self._faults and self._faults[0][0] < last:
                b = self._faults[0][0]
            grid = self._grid(2 * a, 2 * (b - a) + 1)
            self.kernel(self.state, self.rotor, self.command, self.efficiency, self.alloc, self.phys, grid, self.dt, b - a, self.aux)
            a = b
        while self._faults and self._faults[0][0] <= last:
            _, row, rotor, eff = self._faults.pop(0)
            self.efficiency[row, rotor] = eff
        self.tick += 1

    def health(self, reference_position: np.ndarray | None) -> dict[int, str]:
        """The samples that are not sane, each with the reason (:func:`~hexrotor_sim.plant.health.health`); empty while all are."""
        check = reference_position is not None
        rx, ry, rz = (float(x) for x in reference_position) if check else (0.0, 0.0, 0.0)
        codes = np.zeros(self.n, dtype=np.int64)
        health(self.state, rx, ry, rz, check, self.divergence_error, codes)
        return {int(b): reason(codes[b], self.divergence_error) for b in np.flatnonzero(codes)}
