"""ROS-free closed-loop runner, with exactly the multirate semantics of the node graph.

Timing (``docs/architecture.md`` has the same protocol for the nodes):

* control ticks at ``t_k = k / attitude_rate`` (k = 0, 1, ...), the plant integrates
  ``1 / (attitude_rate dt)`` fixed steps between ticks with the rotor command held (ZOH);
* at a tick the odometry sample of ``t_k`` is taken (with noise if the scenario has any);
* on every ``attitude_rate / position_rate``-th tick (including t = 0) the reference is
  evaluated at ``t_k`` and the position loop computes a new setpoint from that sample;
* then the attitude loop computes the rotor speeds from the same sample and the latest
  setpoint; they act on ``[t_k, t_k+1)``.

The loop is flown compiled end to end (:mod:`hexrotor_control.runner.compiled`: the same
kernels, the same samples to the last bit) whenever it can be; ``compiled=False`` flies it
tick by tick from Python, the reference ``test_compiled`` holds it to.

Usage::

    hexrotor-run --scenario helix --position-controller ta_smrc --attitude-controller ga_stsmc
"""

from __future__ import annotations

import math
from collections.abc import Collection, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from hexrotor_control.laws.loops import AttitudeLoop, LoopConfig, PositionLoop, check_rates
from hexrotor_control.laws.trajectory import ScenarioReference, attitude_setpoint
from hexrotor_control.laws.types import AttitudeSetpoint
from hexrotor_control.runner.compiled import fly, supported
from hexrotor_control.runner.odometry_delay import DelayLine, delay_ticks
from hexrotor_control.runner.recorder import Recorder, _errors  # noqa: F401 (_errors: the recorder's compiled pass, tested from here)
from hexrotor_sim import metrics as mt
from hexrotor_sim.plant.health import DIVERGENCE_ERROR
from hexrotor_sim.plant.rotation import euler_to_quat, quat_to_euler
from hexrotor_sim.plant.vehicle import SimulatedVehicle, nominal_airframe
from hexrotor_sim.scenarios.schema import Scenario


@dataclass
class RunResult:
    """Outcome of one run: status, time series at the attitude rate, and metrics."""

    scenario: str
    position_controller: str
    attitude_controller: str
    status: str
    series: dict[str, np.ndarray] = field(repr=False)
    metrics: dict[str, float] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        """True when the run reached its end without diverging."""
        return self.status == "ok"

    def save(self, path: str | Path) -> Path:
        """Write the series and metrics to an ``.npz`` file."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        names, values = np.array(list(self.metrics)), np.array(list(self.metrics.values()))
        np.savez_compressed(path, **self.series, metric_names=names, metric_values=values)
        return path


def attitude_command(sp: AttitudeSetpoint) -> tuple[tuple[float, float, float, float], float]:
    """The setpoint as the sim node receives it (``command/attitude`` quaternion, ``command/thrust``): what an ideal-attitude plant holds."""
    return euler_to_quat(float(sp.roll), float(sp.pitch), float(sp.yaw)), float(sp.thrust)


def score_series(series: dict[str, np.ndarray], sc: Scenario, only: Collection[str] | None = None) -> dict[str, float]:
    """Metrics of a run's series under its scenario's settings, with the nominal airframe (empty if too short).

    ``only``: the metrics wanted (:func:`~hexrotor_sim.metrics.score_batch`; all by default).
    """
    return score_series_batch({k: (v if k == "t" else v[None]) for k, v in series.items()}, [sc], only=only)[0]


def score_series_batch(
    series: dict[str, np.ndarray], scenarios: Sequence[Scenario], samples: Sequence[int] | None = None, only: Collection[str] | None = None
) -> dict[int, dict[str, float]]:
    """:func:`score_series` of runs of one time base at once: ``series["t"]`` is (n,), the others (B, n, ...).

    Scores the batch rows ``samples`` (all by default), row ``b`` under ``scenarios[b]``;
    returns their metrics by row. Rows with the same metric settings are scored together.
    ``only``: the metrics wanted (:func:`~hexrotor_sim.metrics.score_batch`; all by default).
    """
    samples = list(range(len(scenarios))) if samples is None else list(samples)
    if len(series["t"]) < 2:
        return {b: {} for b in samples}
    af = nominal_airframe()
    groups: dict[tuple[float, bool], list[int]] = {}
    for b in samples:
        groups.setdefault((scenarios[b].metrics.transient, scenarios[b].is_attitude_only), []).append(b)
    out: dict[int, dict[str, float]] = {}
    for (transient, attitude_only), rows in groups.items():
        everyone = rows == list(range(series["att_error"].shape[0]))  # every row, in order
        part = series if everyone else {k: (v if k == "t" else v[rows]) for k, v in series.items()}  # a copy of those rows
        m = mt.score_batch(part, transient, attitude_only, af.gravity, af.inertia, only)
        for i, b in enumerate(rows):
            out[b] = {k: float(v[i]) for k, v in m.items()}
    return out


def simulate(
    sc: Scenario,
    config: LoopConfig,
    dt: float = 1e-3,
    duration: float | None = None,
    divergence_error: float = DIVERGENCE_ERROR,
    compiled: bool | None = None,
) -> RunResult:
    """Run one scenario closed-loop without ROS.

    Parameters
    ----------
    sc : Scenario
        What to fly.
    config : LoopConfig
        Both loops' parameters (laws and rates).
    dt : float
        Plant step, s; must divide the attitude period.
    duration : float, optional
        Override the scenario's duration, s.
    divergence_error : float
        Position error (m) beyond which the run is stopped as diverged.
    compiled : bool, optional
        Fly the loop compiled end to end (:mod:`hexrotor_control.runner.compiled`, the same
        samples) or tick by tick from Python (False). Default: compiled whenever
        :func:`~hexrotor_control.runner.compiled.supported` says it can.

    Returns
    -------
    RunResult
    """
    late = delay_ticks(sc, 1.0 / config.attitude_rate)  # refuses message faults this runner does not fly
    if compiled is None:
        compiled = supported([sc], config) is None
    if compiled:
        rec, _, (status,) = fly([sc], config, dt, divergence_error, single=True, duration=duration)
        series = rec.series()
        res = RunResult(sc.name, config.position["controller"], config.attitude["controller"], status, series)
        res.metrics = score_series(series, sc)
        return res
    af = nominal_airframe()
    veh = SimulatedVehicle(sc, config.attitude_rate, dt, divergence_error)
    if duration is not None:
        veh.ticks = int(round(duration / veh.period))
    pos_loop = None if sc.is_attitude_only else PositionLoop(config, af)
    att_loop = AttitudeLoop(config, af)
    ref_fn = None if sc.is_attitude_only else ScenarioReference(sc.compile())
    every = check_rates(config.position_rate, config.attitude_rate)
    rec = Recorder(veh.ticks, None, att_loop.law, None if pos_loop is None else pos_loop.law)
    status = "ok"
    ref = None
    efficiency = None
    delayed = DelayLine([late]) if late else None
    for k in range(veh.ticks):
        t = veh.t
        p, v, q, w = veh.measure() if delayed is None else delayed(*veh.measure())
        eta = np.array(quat_to_euler(*q))
        try:
            if k % every == 0:
                if pos_loop is not None:
                    ref = ref_fn(t)
                    att_loop.set_setpoint(pos_loop.step(p, v, ref))
                else:
                    att_loop.set_setpoint(attitude_setpoint(sc, t, af.mass, af.gravity))
            eff = veh.known_efficiency(t)
            if eff is not None and eff != efficiency:
                att_loop.mixer.set_efficiency(eff)
                efficiency = eff
            cmd = att_loop.step(eta, w)
            rec.add(k, t, veh.plant.state, ref, pos_loop, att_loop, cmd)
            veh.apply(cmd, attitude_command(att_loop.setpoint) if veh.uses_attitude_command else None)
        except (FloatingPointError, ValueError) as exc:
            status = f"diverged at t={t:.3f} s: {exc}"
            break
        reason = veh.health(None if ref is None else ref.position)
        if reason:
            status = f"diverged at t={t:.3f} s: {reason}"
            break
    series = rec.series()
    res = RunResult(sc.name, config.position["controller"], config.attitude["controller"], status, series)
    res.metrics = score_series(series, sc)
    return res


SUMMARY = [
    ("pos_max_x", "max ex (m)", "{:.4f}"),
    ("pos_max_y", "max ey (m)", "{:.4f}"),
    ("pos_max_z", "max ez (m)", "{:.4f}"),
    ("pos_rms_x", "rms ex", "{:.4f}"),
    ("pos_rms_y", "rms ey", "{:.4f}"),
    ("pos_rms_z", "rms ez", "{:.4f}"),
    ("att_max_roll_deg", "max e_roll (deg)", "{:.3f}"),
    ("att_max_pitch_deg", "max e_pitch (deg)", "{:.3f}"),
    ("att_max_yaw_deg", "max e_yaw (deg)", "{:.3f}"),
    ("att_settle_roll_s", "settle roll (s)", "{:.3f}"),
    ("att_overshoot_roll_pct", "overshoot roll (%)", "{:.1f}"),
    ("rotor_tv_rate", "rotor TV ((rad/s)/s)", "{:.0f}"),
    ("rotor_saturated_frac", "rotor sat. frac", "{:.3f}"),
]


def format_table(results: list[RunResult], keys: list[tuple[str, str, str]] | None = None) -> str:
    """Markdown table of runs (rows) by metrics (columns)."""
    keys = keys or SUMMARY
    keys = [k for k in keys if any(k[0] in r.metrics for r in results)]
    head = "| scenario | position | attitude | status | " + " | ".join(k[1] for k in keys) + " |"
    sep = "|" + "---|" * (4 + len(keys))
    rows = [head, sep]
    for r in results:
        cells = []
        for key, _, fmt in keys:
            v = r.metrics.get(key)
            cells.append("-" if v is None or (isinstance(v, float) and math.isnan(v)) else fmt.format(v))
        status = r.status if r.ok else r.status.split(":")[0]
        rows.append(f"| {r.scenario} | {r.position_controller} | {r.attitude_controller} | {status} | " + " | ".join(cells) + " |")
    return "\n".join(rows)
