"""Run the paper's scenarios with every controller pair and write the results table.

Usage::

    hexrotor-compare --out docs/results_core.md

Runs {position, attitude, helix} x {TA-SMRC+GA-STSMC, SMC+SMC, PID+PID} for each parameter
preset (``bounded`` and ``paper``, see ``docs/controllers.md``) with the ROS-free runner,
and writes one markdown file. The file is the command's output; it is never edited by hand.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from hexrotor_control.tools.reproduce.comparison import report, run_all


def main(argv: list[str] | None = None) -> int:
    """Entry point: run everything, print and write the report."""
    ap = argparse.ArgumentParser(prog="hexrotor-compare", description="Nine runs per preset, one table.")
    ap.add_argument("--out", default="docs/results_core.md")
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args(argv)
    text = report(run_all(a.workers))
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(text + "\n", encoding="utf-8")
    print(text)
    print(f"\nwritten to {a.out}")
    return 0



if __name__ == "__main__":
    sys.exit(main())
