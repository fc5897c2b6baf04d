"""hexrotor-campaign: run a campaign file (:mod:`hexrotor_control.runner.campaign_spec`), print its table, write its files.

Under ``--out``: ``summary.md`` (the table), ``samples.csv`` (one row per sample and pair),
``error_cdf.png`` and the worst samples as scenario files (``worst/<pair>/``). With several
campaigns, each one's under ``--out/<name>/`` and their success rates side by side in
``--out/<name>_<name>.md``, with the paired tests and the ranking check.
"""

from __future__ import annotations

from pathlib import Path

from hexrotor_control.runner.campaign import run, table
from hexrotor_control.tools.analysis.campaign_outputs import side_by_side, write
from hexrotor_control.tools.run_config import resolve_campaign
from hexrotor_sim.scenarios.schema import ScenarioError


def main(argv: list[str] | None = None) -> int:
    """Entry point ``hexrotor-campaign``."""
    import argparse
    import sys
    import time

    ap = argparse.ArgumentParser(prog="hexrotor-campaign", description=__doc__.split("\n\n")[0])
    ap.add_argument("campaign", nargs="+", help="campaign file (YAML) or shipped name; several: each flown, then side by side")
    ap.add_argument("--workers", type=int, default=1, help="processes (local), Dask workers or Ray CPUs")
    ap.add_argument("--backend", choices=("local", "dask", "ray"), default="local")
    ap.add_argument("--address", help="an existing Dask scheduler or Ray cluster to use instead of a local one")
    ap.add_argument("--out", help="write summary.md, samples.csv, plots and the worst samples' scenario files here")
    ap.add_argument("--worst", type=int, default=3, help="worst samples per pair written as scenario files")
    ap.add_argument("--params", help="comma-separated presets (or parameter files) flown side by side, e.g. paper,bounded,tuned (default: the campaign's)")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--loop", choices=("compiled", "python"), default="compiled", help="the runners' loop: compiled (default) or from Python (same rows)")
    a = ap.parse_args(argv)
    params = [p.strip() for p in a.params.split(",") if p.strip()] if a.params else None
    runs = []
    for name in a.campaign:
        try:
            camp, flown = resolve_campaign(name, params)
            t0 = time.monotonic()
            rows = run(camp, flown, a.workers, a.backend, not a.no_progress, a.address, a.loop == "compiled")
            wall = time.monotonic() - t0
        except (ScenarioError, ValueError, FileNotFoundError) as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        print(table(camp, rows))
        n = len(rows)
        vs = sum(camp.scenario(first).duration * count for _, first, count, _, _ in camp.bases) * n / camp.spec.samples
        print(f"\n{n} runs ({vs:.0f} vehicle-seconds) in {wall:.1f} s wall with {a.workers} {a.backend} worker(s): {vs / wall:.0f} vehicle-s/s")
        if a.out:
            for p in write(camp, rows, Path(a.out) / camp.spec.name if len(a.campaign) > 1 else Path(a.out), a.worst):
                print(f"written: {p}")
        runs.append((camp, rows))
    if a.out and len(runs) > 1:
        command = f"hexrotor-campaign {' '.join(a.campaign)}" + (f" --params {a.params}" if a.params else "") + f" --workers {a.workers} --out {a.out}"
        print(f"written: {side_by_side(runs, Path(a.out), command)}")
    return 0


if __name__ == "__main__":
    import sys

    sys.exit(main())
