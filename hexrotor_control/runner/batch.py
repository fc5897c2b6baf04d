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

from collections.abc import Collection, Sequence

import numpy as np

from hexrotor_control.laws.loops import AttitudeLoop, LoopConfig, PositionLoop, check_rates
from hexrotor_control.laws.trajectory import ScenarioReference, attitude_setpoint
from hexrotor_control.laws.types import AttitudeSetpoint, PositionReference
from hexrotor_control.runner.compiled import fly, supported
from hexrotor_control.runner.odometry_delay import DelayLine, delay_ticks
from hexrotor_control.runner.recorder import Recorder
from hexrotor_control.runner.run import RunResult, score_series, score_series_batch
from hexrotor_sim.plant.batch_vehicle import BatchVehicle
from hexrotor_sim.plant.health import DIVERGENCE_ERROR
from hexrotor_sim.plant.rotation import euler_to_quat_batch, quat_to_euler_batch
from hexrotor_sim.plant.vehicle import known_efficiency, nominal_airframe
from hexrotor_sim.scenarios.schema import Scenario, ScenarioError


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
    divergence_error: float = DIVERGENCE_ERROR,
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
    late = [delay_ticks(sc, 1.0 / config.attitude_rate) for sc in scenarios]  # refuses message faults this runner does not fly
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
    delayed = DelayLine(late) if any(late) else None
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
            p, v, q, w = veh.measure() if delayed is None else delayed(*veh.measure())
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
