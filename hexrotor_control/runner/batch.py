"""Batched ROS-free runner: many vehicles at once, with the single runner's semantics.

Every sample is an ordinary :class:`~hexrotor_sim.scenarios.schema.Scenario` (its own plant
parameters, disturbances, wind, noise, faults, initial state); they share the reference,
the duration and the loop rates. The plant is the same compiled kernel
(:func:`hexrotor_sim.plant.dynamics.rk4_advance`) and the laws the same kernels, called on arrays
with a leading batch axis, so sample ``b`` of a batch follows the same arithmetic as
:func:`hexrotor_control.runner.run.simulate` on that scenario alone (``test_batch`` checks 1e-9).

As the single runner, it flies the loop compiled end to end
(:func:`hexrotor_control.runner.compiled.fly`, bit for bit the same samples) unless told
``compiled=False``.

A sample that diverges is finished at the same tick and with the same status as the single
runner would finish it; the batch goes on with the others (the dead row keeps being computed,
with its NaNs, and is ignored).
"""

from __future__ import annotations

import math
from collections.abc import Collection, Sequence

import numpy as np

from hexrotor_control.laws.loops import AttitudeLoop, LoopConfig, PositionLoop, check_rates
from hexrotor_control.laws.trajectory import ScenarioReference, attitude_setpoint
from hexrotor_control.laws.types import AttitudeSetpoint, PositionReference
from hexrotor_control.runner.compiled import fly, supported
from hexrotor_control.runner.run import Recorder, RunResult, score_series, score_series_batch
from hexrotor_sim._jit import njit
from hexrotor_sim.plant.disturbances import fill_many
from hexrotor_sim.plant.dynamics import fault_step
from hexrotor_sim.plant.rotation import euler_to_quat, euler_to_quat_batch, quat_to_euler, quat_to_euler_batch
from hexrotor_sim.plant.vehicle import SimulatedVehicle, known_efficiency, nominal_airframe
from hexrotor_sim.scenarios.schema import Scenario, ScenarioError


@njit
def _add_noise(s, std, z):  # noqa: ANN001, ANN202
    """The single vehicle's odometry noise on every noisy row of ``s`` (B, 13): position, velocity, attitude (Euler), rates."""
    for b in range(s.shape[0]):
        sp, sv, sa, sw = std[b, 0], std[b, 1], std[b, 2], std[b, 3]
        if sp == 0.0 and sv == 0.0 and sa == 0.0 and sw == 0.0:
            continue
        for i in range(3):
            s[b, i] = s[b, i] + sp * z[b, i]
            s[b, 3 + i] = s[b, 3 + i] + sv * z[b, 3 + i]
            s[b, 10 + i] = s[b, 10 + i] + sw * z[b, 9 + i]
        r, p, y = quat_to_euler(s[b, 6], s[b, 7], s[b, 8], s[b, 9])
        s[b, 6], s[b, 7], s[b, 8], s[b, 9] = euler_to_quat(r + sa * z[b, 6], p + sa * z[b, 7], y + sa * z[b, 8])


class BatchVehicle:
    """The plants and odometry of many scenarios, stepped one attitude period at a time.

    Built from one :class:`~hexrotor_sim.plant.vehicle.SimulatedVehicle` per scenario (the one
    definition of a scenario's plant, initial state, disturbances and noise), whose state is
    then stacked along a batch axis.
    """

    def __init__(self, scenarios: Sequence[Scenario], attitude_rate: float, dt: float = 1e-3, divergence_error: float = 50.0, block: int = 512) -> None:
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

    def _noise_row(self) -> np.ndarray:
        k = self.tick - self._noise_start
        if k >= self._noise.shape[1]:
            block = 1024
            if self._noise.shape[1] != block:
                self._noise = np.zeros((self.n, block, 12))  # a noiseless sample's rows stay 0
            for b in self._noisy:
                self.vehicles[b]._rng.standard_normal(out=self._noise[b])
            self._noise_start, k = self.tick, 0
        return self._noise[:, k]

    def measure(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Odometry of this tick, (B, 3), (B, 3), (B, 4), (B, 3): truth plus each sample's noise."""
        s = self.state.copy()
        if self._noisy:
            _add_noise(s, self._std, self._noise_row())  # a noiseless sample has std 0: unchanged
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
        """The samples that are not sane, each with the reason (the single vehicle's rule); empty while all are."""
        ref = np.full(3, np.nan) if reference_position is None else np.asarray(reference_position, dtype=float)
        codes = _health(self.state, ref, reference_position is not None, self.divergence_error)
        reasons = ("non-finite state", f"position error above {self.divergence_error} m", "vehicle upside down")
        return {int(b): reasons[codes[b] - 1] for b in np.flatnonzero(codes)}


@njit
def _health(s, ref, check_ref, limit):  # noqa: ANN001, ANN202
    """Per row: 0 sane, 1 non-finite state, 2 too far from the reference, 3 upside down (the single vehicle's order)."""
    codes = np.zeros(s.shape[0], dtype=np.int64)
    for b in range(s.shape[0]):
        finite = True
        for i in range(13):
            if not np.isfinite(s[b, i]):
                finite = False
        if not finite:
            codes[b] = 1
        elif check_ref and math.sqrt((s[b, 0] - ref[0]) ** 2 + (s[b, 1] - ref[1]) ** 2 + (s[b, 2] - ref[2]) ** 2) > limit:
            codes[b] = 2
        elif 1.0 - 2.0 * (s[b, 6] ** 2 + s[b, 7] ** 2) < 0.0:
            codes[b] = 3
    return codes


def _reference_of(sc: Scenario) -> tuple:
    c = sc.compile()
    fns = (c.position, c.yaw) if c.position is not None else (c.attitude,)
    return (sc.reference.kind, getattr(sc.reference, "thrust", None), *(tuple(f.exprs) for f in fns))


def _same_reference(scenarios: Sequence[Scenario]) -> None:
    """The samples of a batch fly one reference (the expressions once their constants are in)."""
    ref0 = _reference_of(scenarios[0])
    for sc in scenarios[1:]:
        if _reference_of(sc) != ref0:
            raise ScenarioError(f"a batch shares one reference: {sc.name!r} differs from {scenarios[0].name!r}")


def simulate_batch(
    scenarios: Sequence[Scenario],
    config: LoopConfig,
    dt: float = 1e-3,
    divergence_error: float = 50.0,
    compiled: bool | None = None,
    shared: dict | None = None,
    metrics: Collection[str] | None = None,
) -> list[RunResult]:
    """Run many scenarios closed-loop at once; one :class:`RunResult` per scenario, as :func:`~hexrotor_control.runner.run.simulate` gives.

    Parameters
    ----------
    scenarios : sequence of Scenario
        The samples (one reference, one duration; anything else may differ).
    config : LoopConfig
        Both loops' parameters, shared by the batch.
    dt : float
        Plant step, s.
    divergence_error : float
        Position error (m) beyond which a sample is stopped as diverged.
    compiled : bool, optional
        Fly the loop compiled end to end (:func:`hexrotor_control.runner.compiled.fly`, the same
        samples) or tick by tick from Python (False). Default: compiled whenever
        :func:`~hexrotor_control.runner.compiled.supported` says it can.
    shared : dict, optional
        The compiled loop's inputs kept for the next configuration flown on the same
        scenarios (the same list; :func:`~hexrotor_control.runner.compiled.fly`).
    metrics : collection of str, optional
        The metrics wanted (a campaign's): the others may be left out of each result's (all by default).
    """
    scenarios = list(scenarios)
    if not scenarios:
        return []
    for sc in scenarios:
        if sc.message_faults:
            raise ScenarioError(f"scenario {sc.name!r} has message_faults: they act on the node graph's topics, which this runner does not have")
    _same_reference(scenarios)
    if compiled is None:
        compiled = supported(scenarios, config) is None
    if compiled:
        recs, rows, status = fly(scenarios, config, dt, divergence_error, shared=shared)
        return _results(scenarios, config, recs, rows, status, metrics)
    sc0 = scenarios[0]
    n = len(scenarios)
    af = nominal_airframe()
    veh = BatchVehicle(scenarios, config.attitude_rate, dt, divergence_error)
    pos_loop = None if sc0.is_attitude_only else PositionLoop(config, af, batch=n)
    att_loop = AttitudeLoop(config, af, batch=n)
    ref_fn = None if sc0.is_attitude_only else ScenarioReference(sc0.compile())
    every = check_rates(config.position_rate, config.attitude_rate)
    recs = Recorder(veh.ticks, n, att_loop.law, None if pos_loop is None else pos_loop.law)
    rows = np.full(n, veh.ticks)
    status = ["ok"] * n
    alive = np.ones(n, dtype=bool)
    ref = None
    efficiency: list[list[float] | None] = [None] * n
    # the instants a sample's mixer may learn of a fault: t = 0 (the single runner asks from the first tick) and each detection
    told = [sc for sc in scenarios if sc.allocation.reallocate and sc.faults]
    eff_times = sorted({0.0, *(f.time + sc.allocation.detection_delay for sc in told for f in sc.faults)}) if told else []

    def finish(b: int, k: int, reason: str, t: float) -> None:
        alive[b] = False
        rows[b] = k
        status[b] = f"diverged at t={t:.3f} s: {reason}"

    with np.errstate(all="ignore"):  # a dead sample's NaNs are its own
        for k in range(veh.ticks):
            if not alive.any():
                break
            t = veh.t
            p, v, q, w = veh.measure()
            eta = quat_to_euler_batch(q)
            bad = np.zeros(n, dtype=bool)
            if k % every == 0:
                if pos_loop is not None:
                    r1 = ref_fn(t)
                    ref = PositionReference(*(np.broadcast_to(x, (n, 3)) for x in (r1.position, r1.velocity, r1.acceleration)), r1.yaw, r1.yaw_rate)
                    att_loop.set_setpoint(pos_loop.step(p, v, ref))
                    bad |= pos_loop.bad
                else:
                    sp = attitude_setpoint(sc0, t, af.mass, af.gravity)
                    att_loop.set_setpoint(AttitudeSetpoint(*(np.full(n, x) for x in (sp.roll, sp.pitch, sp.yaw, sp.thrust)), np.zeros(n, dtype=bool)))
            if eff_times and eff_times[0] <= t + 1e-12:
                while eff_times and eff_times[0] <= t + 1e-12:
                    eff_times.pop(0)
                for b, sc in enumerate(scenarios):
                    eff = known_efficiency(sc, t)
                    if eff is not None and eff != efficiency[b]:
                        att_loop.mixer.set_efficiency(eff, row=b)
                        efficiency[b] = eff
            cmd = att_loop.step(eta, w)
            bad |= att_loop.bad
            for b in np.flatnonzero(bad & alive):
                finish(b, k, "control law produced non-finite output", t)
            recs.add(k, t, veh.state, ref, pos_loop, att_loop, cmd)
            held = None
            if veh.uses_attitude_command:
                sp = att_loop.setpoint
                held = (euler_to_quat_batch(np.stack([sp.roll, sp.pitch, sp.yaw], axis=-1).astype(float)), np.asarray(sp.thrust, dtype=float))
            veh.apply(np.where(np.isfinite(cmd), cmd, 0.0), held)
            for b, reason in veh.health(None if ref is None else ref.position[0]).items():
                if alive[b]:
                    finish(b, k + 1, reason, t)
    return _results(scenarios, config, recs, list(rows), status, metrics)


def _results(
    scenarios: Sequence[Scenario], config: LoopConfig, recs: Recorder, rows: Sequence[int], status: Sequence[str], only: Collection[str] | None = None
) -> list[RunResult]:
    """One :class:`RunResult` per sample from the batch's recorder: its first ``rows[b]`` ticks, scored."""
    results = []
    ticks = recs.big["state"].shape[0]
    full = [b for b in range(len(scenarios)) if rows[b] == ticks]  # scored together; a sample that ended early, on its own rows
    with np.errstate(all="ignore"):  # rows past a finished sample's end are not read
        scored = score_series_batch(recs.derived(), scenarios, full, only) if full else {}
    for b, sc in enumerate(scenarios):
        series = recs.series(b, rows[b])
        res = RunResult(sc.name, config.position["controller"], config.attitude["controller"], status[b], series)
        res.metrics = scored[b] if b in scored else score_series(series, sc, only)
        results.append(res)
    return results
