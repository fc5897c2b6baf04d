"""hexrotor-run: one scenario closed-loop without ROS (:func:`hexrotor_control.runner.run.simulate`), its metrics table.

Usage::

    hexrotor-run --scenario helix --position-controller ta_smrc --attitude-controller ga_stsmc
"""

from __future__ import annotations

import argparse
import sys

from hexrotor_control.graph.bag import BagError
from hexrotor_control.laws.params import DEFAULT_PRESET
from hexrotor_control.runner.run import format_table, simulate
from hexrotor_control.tools.cli import add_law_arguments
from hexrotor_control.tools.run_config import resolve_run
from hexrotor_sim.scenarios.schema import ScenarioError

DEFAULT_PARAMS = DEFAULT_PRESET


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the process exit code."""
    ap = argparse.ArgumentParser(prog="hexrotor-run", description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default="helix", help="shipped scenario name, path to a scenario YAML, or a bag (its scenario and parameters flown again)")
    add_law_arguments(ap)
    ap.add_argument("--dt", type=float, default=1e-3, help="plant step, s (default 1 ms)")
    ap.add_argument("--duration", type=float, help="fly this long instead of the scenario's duration, s (its references and disturbances go on)")
    ap.add_argument("--loop", choices=("compiled", "python"), default="compiled", help="the loop compiled end to end (default) or from Python (same samples)")
    ap.add_argument("--out", help="write the time series here (.npz)")
    ap.add_argument("--all-metrics", action="store_true", help="print every metric, not the summary")
    a = ap.parse_args(argv)
    try:
        run = resolve_run(a.scenario, a.params, a.position_controller, a.attitude_controller)
        res = simulate(run.scenario, run.loops, dt=a.dt, duration=a.duration, compiled=a.loop == "compiled")
    except (ScenarioError, ValueError, OSError, BagError) as exc:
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
