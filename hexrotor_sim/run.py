"""ROS-free closed-loop runner, with exactly the multirate semantics of the node graph.

Timing (``docs/architecture.md`` has the same protocol for the nodes):

* control ticks at ``t_k = k / attitude_rate`` (k = 0, 1, ...), the plant integrates
  ``1 / (attitude_rate dt)`` fixed steps between ticks with the rotor command held (ZOH);
* at a tick the odometry sample of ``t_k`` is taken (with noise if the scenario has any);
* on every ``attitude_rate / position_rate``-th tick (including t = 0) the reference is
  evaluated at ``t_k`` and the position loop computes a new setpoint from that sample;
* then the attitude loop computes the rotor speeds from the same sample and the latest
  setpoint; they act on ``[t_k, t_k+1)``.

Usage::

    python -m hexrotor_sim.run --scenario helix --position-controller ta_smrc --attitude-controller ga_stsmc
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from hexrotor_control.loops import AttitudeLoop, LoopConfig, PositionLoop, check_rates
from hexrotor_control.trajectory import ScenarioReference
from hexrotor_control.types import AttitudeSetpoint

from . import metrics as mt
from .rotation import quat_to_euler, quat_to_euler_batch
from .scenario import Scenario, ScenarioError, load
from .vehicle import SimulatedVehicle, nominal_airframe

DEFAULT_PARAMS = "bounded"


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


def attitude_setpoint(sc: Scenario, t: float, mass: float, gravity: float) -> AttitudeSetpoint:
    """Setpoint of an attitude-only scenario at ``t`` (thrust held as the scenario says)."""
    r, p, y = sc.compile().attitude(t, 0)
    thrust = mass * gravity
    if sc.reference.thrust == "tilt_compensated":
        thrust /= max(math.cos(r) * math.cos(p), 0.2)
    return AttitudeSetpoint(r, p, y, thrust)


def score_series(series: dict[str, np.ndarray], sc: Scenario) -> dict[str, float]:
    """Metrics of a run's series under its scenario's settings, with the nominal airframe (empty if too short)."""
    if len(series["t"]) < 2:
        return {}
    af = nominal_airframe()
    return mt.score(series, sc.metrics.transient, sc.is_attitude_only, af.gravity, af.inertia)


def simulate(
    sc: Scenario,
    config: LoopConfig,
    dt: float = 1e-3,
    duration: float | None = None,
    divergence_error: float = 50.0,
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

    Returns
    -------
    RunResult
    """
    if sc.message_faults:
        raise ScenarioError(
            f"scenario {sc.name!r} has message_faults: they act on the node graph's topics, which this runner does not have;"
            f" fly it with hexrotor-bringup --scenario {sc.name}"
        )
    af = nominal_airframe()
    veh = SimulatedVehicle(sc, config.attitude_rate, dt, divergence_error)
    if duration is not None:
        veh.ticks = int(round(duration / veh.period))
    pos_loop = None if sc.is_attitude_only else PositionLoop(config, af)
    att_loop = AttitudeLoop(config, af)
    ref_fn = None if sc.is_attitude_only else ScenarioReference(sc.compile())
    every = check_rates(config.position_rate, config.attitude_rate)
    rec = _Recorder(veh.ticks, att_loop.law)
    status = "ok"
    ref = None
    efficiency = None
    for k in range(veh.ticks):
        t = veh.t
        p, v, q, w = veh.measure()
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
            rec.add(k, t, veh.plant, ref, pos_loop, att_loop, cmd)
            veh.apply(cmd)
        except (FloatingPointError, ValueError) as exc:
            status = f"diverged at t={t:.3f} s: {exc}"
            break
        reason = veh.health(None if ref is None else ref.position)
        if reason:
            status = f"diverged at t={t:.3f} s: {reason}"
            break
    series = rec.finish()
    res = RunResult(sc.name, config.position["controller"], config.attitude["controller"], status, series)
    res.metrics = score_series(series, sc)
    return res


class _Recorder:
    """Preallocated time series at the attitude rate: raw rows per tick, derived columns at the end."""

    def __init__(self, n: int, law: object) -> None:
        z = lambda *s: np.full((n, *s), np.nan)  # noqa: E731
        self.n = 0
        self.t = z()
        self.state = z(13)
        self.ref = z(6)
        self.force = z(3)
        self.setpoint = z(4)
        self.filtered = z(3)
        self.torque = z(3)
        self.rotor_cmd = z(6)
        self.saturated = z()
        self.att_surface = z(3)
        self.pos_surface = z(3)
        self.d_hat = z(3)
        self.gains = z(6) if hasattr(law, "k1") else None

    def add(self, k, t, plant, ref, pos_loop, att_loop, cmd) -> None:  # noqa: ANN001
        self.t[k] = t
        self.state[k] = plant.state
        sp = att_loop.setpoint
        self.setpoint[k] = (sp.roll, sp.pitch, sp.yaw, sp.thrust)
        self.filtered[k] = att_loop.filtered[0]
        self.torque[k] = att_loop.torque
        self.rotor_cmd[k] = cmd
        self.saturated[k] = att_loop.mixer.saturated
        law = att_loop.law
        if hasattr(law, "sliding_surface"):
            self.att_surface[k] = law.sliding_surface
        if self.gains is not None:
            self.gains[k, :3], self.gains[k, 3:] = law.k1, law.k2
        if ref is not None:
            self.ref[k, :3], self.ref[k, 3:] = ref.position, ref.velocity
            self.force[k] = pos_loop.force
            plaw = pos_loop.law
            if hasattr(plaw, "sliding_surface"):
                self.pos_surface[k] = plaw.sliding_surface
            if hasattr(plaw, "disturbance_estimate"):
                self.d_hat[k] = plaw.disturbance_estimate
        else:
            self.force[k] = 0.0
        self.n = k + 1

    def finish(self) -> dict[str, np.ndarray]:
        n = self.n
        s = self.state[:n]
        q = s[:, 6:10]
        euler = quat_to_euler_batch(np.ascontiguousarray(q))
        setpoint = self.setpoint[:n, :3]
        d = {
            "t": self.t[:n],
            "position": s[:, 0:3],
            "velocity": s[:, 3:6],
            "quaternion": q,
            "euler": euler,
            "angular_velocity": s[:, 10:13],
            "ref_position": self.ref[:n, :3],
            "ref_velocity": self.ref[:n, 3:],
            "pos_error": s[:, 0:3] - self.ref[:n, :3],
            "force": self.force[:n],
            "setpoint": setpoint,
            "thrust": self.setpoint[:n, 3],
            "setpoint_filtered": self.filtered[:n],
            "att_error": (euler - setpoint + np.pi) % (2 * np.pi) - np.pi,
            "torque": self.torque[:n],
            "rotor_cmd": self.rotor_cmd[:n],
            "rotor_saturated": self.saturated[:n],
            "att_surface": self.att_surface[:n],
            "pos_surface": self.pos_surface[:n],
            "disturbance_estimate": self.d_hat[:n],
        }
        if self.gains is not None:
            d["k1"], d["k2"] = self.gains[:n, :3], self.gains[:n, 3:]
        return {k: np.ascontiguousarray(v) for k, v in d.items()}


# ---------------------------------------------------------------------------- CLI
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


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the process exit code."""
    ap = argparse.ArgumentParser(prog="python -m hexrotor_sim.run", description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default="helix", help="shipped scenario name or path to a scenario YAML")
    ap.add_argument("--position-controller", choices=("ta_smrc", "smc", "pid"))
    ap.add_argument("--attitude-controller", choices=("ga_stsmc", "smc", "pid"))
    ap.add_argument(
        "--params",
        default=DEFAULT_PARAMS,
        help="parameter preset (paper = Table 3 as printed, bounded = Table 3 + bounded local gain; default) or a ROS params YAML path",
    )
    ap.add_argument("--dt", type=float, default=1e-3, help="plant step, s (default 1 ms)")
    ap.add_argument("--out", help="write the time series here (.npz)")
    ap.add_argument("--all-metrics", action="store_true", help="print every metric, not the summary")
    a = ap.parse_args(argv)
    try:
        sc = load(a.scenario)
        cfg = LoopConfig.from_file(a.params, a.position_controller, a.attitude_controller)
        res = simulate(sc, cfg, dt=a.dt)
    except (ScenarioError, ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(format_table([res]))
    if a.all_metrics:
        for k, v in res.metrics.items():
            print(f"{k:28s} {v:.6g}")
    if a.out:
        print(f"series written to {res.save(a.out)}")
    if not res.ok:
        print(f"run ended early: {res.status}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
