"""The closed loop compiled end to end: the runner's and the batched runner's flight in one numba kernel.

:func:`fly_block` advances a batch of vehicles (one vehicle is a batch of one) over a
stretch of ticks with the multirate semantics of :func:`hexrotor_control.runner.run.simulate`
(module docstring there): odometry with the scenario's noise, the position loop (governor,
law, attitude calculation) every ``attitude_rate / position_rate`` ticks, the attitude loop
(command filter, law, mixer) every tick, the recorder's fields, the plant (with its rotor
faults) over the tick and the health check. Every piece is the kernel the node graph runs
too, called here instead of from Python: the plant models' kernels
(:mod:`hexrotor_sim.plant.dynamics`, :mod:`hexrotor_sim.plant.section_models`), the laws'
(:func:`~hexrotor_control.laws.ta_smrc._ta_smrc_step`, :func:`~hexrotor_control.laws.ga_stsmc._ga_stsmc_step`,
the baselines' in :mod:`hexrotor_control.laws.baselines`), the governor's, the attitude
calculation's, the command filter's and the mixer's. The parameters and the state arrays
are those of the :class:`~hexrotor_control.laws.loops.PositionLoop` and
:class:`~hexrotor_control.laws.loops.AttitudeLoop` objects the Python path builds (one
definition of each), updated in place.

What stays in Python, between stretches: the scenario expressions (the reference at the
position ticks, through the same scalar functions as the Python loop; the disturbances on the
plant's half-step grid, through the same vectorised ones), the odometry noise (each
vehicle's generator, drawn in the same order), and the mixer being told of a rotor fault
(:meth:`~hexrotor_control.laws.mixer.Mixer.set_efficiency`): a stretch ends at each tick
where that may happen. :func:`supported` is the rule for when this path is taken; the Python
loop (``compiled=False``) stays for anything else and is what ``test_compiled`` checks this
against, bit for bit.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from hexrotor_control.laws.attitude_kernel import ATTITUDE_CODES
from hexrotor_control.laws.loops import AttitudeLoop, LoopConfig, PositionLoop, check_rates
from hexrotor_control.laws.position_kernel import POSITION_CODES
from hexrotor_control.laws.trajectory import ScenarioReference, attitude_setpoint
from hexrotor_control.runner.loop_kernel import (
    ATTITUDE_LAW,
    MODEL_CODES,
    POSITION_LAW,
    ROTOR_COMMAND,
    fly_block,
)
from hexrotor_control.runner.odometry_delay import delay_ticks
from hexrotor_control.runner.recorder import Recorder
from hexrotor_sim.plant.batch_vehicle import BatchVehicle
from hexrotor_sim.plant.disturbances import fill_many
from hexrotor_sim.plant.health import DIVERGENCE_ERROR, reason
from hexrotor_sim.plant.vehicle import known_efficiency, nominal_airframe
from hexrotor_sim.scenarios.schema import Scenario

#: most bytes of inputs a flight keeps for the next configuration (:meth:`_Flight.block_inputs`): a 10 s batch of 250 takes 0.4 GB
SHARED_BYTES = 1 << 29


def supported(scenarios: Sequence[Scenario], config: LoopConfig) -> str | None:
    """None when the compiled loop flies these scenarios with this configuration; else why not (the Python loop flies them).

    It needs laws it has kernels for (:data:`POSITION_CODES`, :data:`ATTITUDE_CODES`), a plant
    model it knows (:data:`MODEL_CODES`) and no scenario the :class:`~hexrotor_control.runner.batch.BatchVehicle` refuses.
    """
    if config.position["controller"] not in POSITION_CODES:
        return f"position law {config.position['controller']!r} has no kernel in the compiled loop"
    if config.attitude["controller"] not in ATTITUDE_CODES:
        return f"attitude law {config.attitude['controller']!r} has no kernel in the compiled loop"
    for sc in scenarios:
        if sc.plant.model not in MODEL_CODES:
            return f"plant model {sc.plant.model!r} is not in the compiled loop"
    return None


def _efficiency_ticks(scenarios: Sequence[Scenario], period: float) -> list[int]:
    """The ticks at which a mixer may be told of a rotor fault: 0 (the loop asks from the first tick) and each detection's first tick."""
    ticks = set()
    for sc in scenarios:
        if not (sc.allocation.reallocate and sc.faults):
            continue
        ticks.add(0)
        for f in sc.faults:
            at = f.time + sc.allocation.detection_delay
            k = max(0, math.ceil((at - 1e-12) / period) - 1)
            while not at <= k * period + 1e-12:  # known_efficiency's test, at the tick's time
                k += 1
            ticks.add(k)
    return sorted(ticks)


def fly(
    scenarios: Sequence[Scenario],
    config: LoopConfig,
    dt: float = 1e-3,
    divergence_error: float = DIVERGENCE_ERROR,
    single: bool = False,
    duration: float | None = None,
    block_bytes: int = 1 << 24,
    shared: dict | None = None,
) -> tuple[object, list[int], list[str]]:
    """Fly scenarios of one reference and duration with :func:`fly_block`: the recorder, the ticks each sample flew and its status.

    ``single``: the single runner's semantics and messages (one scenario, recorder without a
    batch axis); otherwise the batched runner's. ``block_bytes`` bounds the disturbance
    samples held at once (a stretch of ticks is at most that many bytes of them). ``shared``: a
    dict that keeps each stretch's inputs (disturbances, noise, references) for the next
    flight of the same scenarios with another configuration (:meth:`_Flight.block_inputs`).
    """
    f = _Flight(list(scenarios), config, dt, divergence_error, single, duration)
    span = max(1, min(4096, block_bytes // (f.n * 9 * 8 * 2 * f.veh.sub)))
    noise = np.zeros((f.n, span, 12))
    k0 = 0
    with np.errstate(all="ignore"):  # a dead sample's NaNs are its own
        while k0 < f.ticks:
            f.tell_mixer(k0)
            k1 = min(f.ticks, k0 + span, *(f.eff_ticks[:1] or [f.ticks]))
            going = fly_block(k0, k1, *f.head, *f.block_inputs(k0, k1, noise, shared), *f.position, *f.attitude, *f.mixing(), *f.recording, *f.late)
            k0 = k1
            if not going:
                break
    rows = [int(x) for x in f.end_tick]
    rec = f.rec
    rec.t[:] = np.arange(f.ticks) * f.veh.period
    rec.n = rec._k0 = max(rows)
    return rec, rows, [_status(int(f.end_code[b]), rows[b], f.fail_vec[b], f.veh.period, divergence_error, single) for b in range(f.n)]


class _Flight:
    """What :func:`fly` hands :func:`fly_block`: the vehicles, the loops' arrays, the recorder's, and each stretch's inputs."""

    def __init__(self, scenarios: list[Scenario], config: LoopConfig, dt: float, divergence_error: float, single: bool, duration: float | None) -> None:
        self.scenarios = scenarios
        self.n = n = len(scenarios)
        self.sc0 = sc0 = scenarios[0]
        self.af = af = nominal_airframe()
        self.veh = veh = BatchVehicle(scenarios, config.attitude_rate, dt, divergence_error)
        self.ticks = veh.ticks if duration is None else int(round(duration / veh.period))
        self.single = single
        batch = None if single else n
        pos_loop = None if sc0.is_attitude_only else PositionLoop(config, af, batch=batch)
        att_loop = AttitudeLoop(config, af, batch=batch)
        self.ref_fn = None if sc0.is_attitude_only else ScenarioReference(sc0.compile())
        self.every = every = check_rates(config.position_rate, config.attitude_rate)
        self.rec = Recorder(self.ticks, batch, att_loop.law, None if pos_loop is None else pos_loop.law)
        self.mixer = att_loop.mixer
        self.eff_ticks = _efficiency_ticks(scenarios, veh.period)
        self._known: list[list[float] | None] = [None] * n
        self._dists = [(b, d) for b, d in enumerate(veh._dist) if d is not None]
        self._key = (tuple(map(id, scenarios)), dt, veh.sub, every, self.ticks)  # what the inputs of a stretch depend on
        # the outputs: which rows fly on, where each ended and why
        self.alive = np.ones(n, dtype=bool)
        self.end_tick = np.full(n, self.ticks, dtype=np.int64)
        self.end_code = np.zeros(n, dtype=np.int64)
        self.fail_vec = np.zeros((n, 6))
        aux = veh.aux if veh.aux is not None else np.zeros((n, 1))
        self.head = (every, veh.sub, veh.dt, single, pos_loop is None, float(divergence_error), MODEL_CODES[sc0.plant.model])
        self.head += (veh.state, veh.rotor, veh.command, veh.efficiency, veh.alloc, veh.phys, aux, veh.lo, veh.hi)
        f = veh._faults
        self.faulting = (
            *(np.array([x[i] for x in f], dtype=np.int64) for i in range(3)),
            np.array([x[3] for x in f], dtype=float),
            np.zeros(1, dtype=np.int64),
        )
        setpoint = np.zeros((n, 4))
        setpoint[:, 3] = af.mass * af.gravity  # the attitude loop's setpoint before the first position tick: hover
        self.held = (np.zeros(11), setpoint, np.zeros((n, 3)))  # the reference, setpoint and force held between position ticks
        # the loops' packed constants (one vehicle's stop at a law output that is not finite) and state (views of the loops' arrays)
        if pos_loop is None:
            no_b = np.zeros(n, dtype=bool)
            self.position = (np.zeros(1), np.zeros((n, 6)), no_b, no_b.copy(), np.zeros((n, 3)), no_b.copy())
        else:
            self.position = (pos_loop._constants, *pos_loop._state)
        filt = att_loop.filter
        filter_state = (np.zeros((n, 3)), np.zeros((n, 3)), np.zeros(1, dtype=bool))  # x, v, started (the first input is taken as is)
        rff = np.ascontiguousarray(filt.rate_feedforward, dtype=float)
        self.attitude = (att_loop._constants, *att_loop._law_state, bool(filt.enabled), *filter_state)
        self.attitude += (rff, float(filt.input_period), np.zeros((n, 3)), np.zeros((n, 3)))  # the rate feed-forward: last setpoint, rate
        big, live = self.rec.big, set(self.rec.live)
        fields = ("state", "ref", "force", "setpoint", "filtered", "torque", "rotor_cmd", "saturated", "att_surface", "pos_surface", "d_hat")
        flags = np.array([k in live for k in ("ref", "att_surface", "pos_surface", "d_hat", "gains")])
        late = np.array([delay_ticks(sc, veh.period) for sc in scenarios], dtype=np.int64)
        self.late = (np.zeros((n, int(late.max()) + 1, 13)), late)  # the odometry's delay line (depth 1: none)
        self.recording = (*(big[k] for k in fields), big.get("gains", np.zeros((1, 1, 6))), flags, self.alive, self.end_tick, self.end_code, self.fail_vec)

    def tell_mixer(self, k: int) -> None:
        """At a tick where a mixer may learn of a fault, tell it (as the Python loop does, sample by sample)."""
        if not (self.eff_ticks and self.eff_ticks[0] <= k):
            return
        self.eff_ticks.pop(0)
        t = k * self.veh.period
        for b, sc in enumerate(self.scenarios):
            eff = known_efficiency(sc, t)
            if eff is not None and eff != self._known[b]:
                self.mixer.set_efficiency(eff, row=None if self.single else b)
                self._known[b] = eff

    def mixing(self) -> tuple:
        """The mixer's efficiencies and pseudo-inverse now (told of a fault, it has new ones)."""
        m = self.mixer
        return np.ascontiguousarray(m.efficiency, dtype=float).reshape(-1, 6), m._pinv

    def block_inputs(self, k0: int, k1: int, noise: np.ndarray, shared: dict | None = None) -> tuple:
        """Ticks ``k0 .. k1 - 1``'s disturbances (half-step grid), odometry noise and references at their position ticks.

        ``shared``: these inputs of the same scenarios flown before with the same rates and
        plant step (another configuration: a campaign's next pair), kept there by stretch.
        """
        veh, every, n = self.veh, self.every, self.n
        j0 = 2 * k0 * veh.sub
        first = -(-k0 // every)  # the stretch's first position tick, counted in position ticks
        key = (self._key, k0, k1)
        if shared is not None and key in shared:
            dist, noise, refs = shared[key]
        else:
            dist = np.zeros((n, 9, 2 * (k1 - k0) * veh.sub + 1))  # a sample without disturbances keeps its zeros
            if self._dists:
                fill_many([d for _, d in self._dists], j0, dist, [b for b, _ in self._dists])
            for b in veh._noisy:  # each sample's generator, in its order
                veh.vehicles[b]._rng.standard_normal(out=noise[b, : k1 - k0])
            times = [p * every * veh.period for p in range(first, (k1 - 1) // every + 1)]  # as the Python loop's tick * period
            if self.ref_fn is not None:
                refs = self.ref_fn.rows(times)
            else:
                refs = np.array([_setpoint_row(attitude_setpoint(self.sc0, t, self.af.mass, self.af.gravity)) for t in times]).reshape(-1, 11)
            size = dist.nbytes + noise[:, : k1 - k0].nbytes + refs.nbytes
            if shared is not None and shared.get("bytes", 0) + size <= SHARED_BYTES:
                shared[key] = (dist, noise[:, : k1 - k0].copy(), refs)
                shared["bytes"] = shared.get("bytes", 0) + size
        return (dist, j0, *self.faulting, noise, np.ascontiguousarray(veh._std, dtype=float), refs, first, *self.held)


def _status(code: int, rows: int, vec: np.ndarray, period: float, divergence_error: float, single: bool) -> str:
    """A sample's status from its end, in the words of the Python loop (single or batched)."""
    if code == 0:
        return "ok"
    k = rows if code in (POSITION_LAW, ATTITUDE_LAW) else rows - 1  # the tick it ended in
    if code in (POSITION_LAW, ATTITUDE_LAW) and not single:
        why = "control law produced non-finite output"
    else:
        why = {
            POSITION_LAW: f"position law produced non-finite output {vec[:3]}",
            ATTITUDE_LAW: f"attitude law produced non-finite torque {vec[:3]}",
            ROTOR_COMMAND: f"non-finite rotor speed command {vec}",
        }.get(code) or reason(code - ROTOR_COMMAND, divergence_error)
    return f"diverged at t={k * period:.3f} s: {why}"


def _setpoint_row(sp: object) -> list[float]:
    return [sp.roll, sp.pitch, sp.yaw, sp.thrust, *([0.0] * 7)]
