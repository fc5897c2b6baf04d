"""hexrotor-analyze: metrics tables and figures from recorded bags (no ROS needed).

    hexrotor-analyze BAG [BAG ...] --out DIR

Writes ``metrics.md``, ``metrics.csv``, ``metrics.json``
(:mod:`hexrotor_control.tools.analysis.bag_metrics`) and the PNG figures of the paper's
Figs. 5-18 (:mod:`hexrotor_control.tools.analysis.figures`).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from hexrotor_control.graph.bag import BagError
from hexrotor_control.runner.run import format_table
from hexrotor_control.tools.analysis.bag_metrics import read_bag, run_result, table, write_tables
from hexrotor_control.tools.analysis.figures import figures


def main(argv: list[str] | None = None) -> int:
    """Entry point ``hexrotor-analyze``."""
    ap = argparse.ArgumentParser(prog="hexrotor-analyze", description="Metrics and figures from recorded bags.")
    ap.add_argument("bags", nargs="+", help="bag directories (one per controller pair)")
    ap.add_argument("--out", default="analysis", help="folder for metrics.{md,csv,json} and the PNG figures")
    ap.add_argument("--namespace", default="", help="vehicle namespace inside the bags (e.g. uav1)")
    ap.add_argument("--no-figures", action="store_true", help="tables only")
    a = ap.parse_args(argv)
    try:
        runs = [read_bag(b, a.namespace) for b in a.bags]
    except (BagError, OSError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    write_tables(runs, out)
    print(format_table([run_result(r) for r in runs]))  # the table the bringup prints at the end of a flight
    print()
    print(table(runs))
    if not a.no_figures:
        for p in figures(runs, out):
            print(f"figure: {p}")
    print(f"tables: {out / 'metrics.md'}, {out / 'metrics.csv'}, {out / 'metrics.json'}")
    return 0



if __name__ == "__main__":
    sys.exit(main())
