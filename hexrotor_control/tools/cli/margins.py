"""hexrotor-margins: the robustness margins of every pair under every preset, per uncertainty axis (:mod:`hexrotor_control.tools.margins`).

Writes the report (``docs/margins.md`` by default), its figure and the axes' campaign files beside it.
"""

from __future__ import annotations

from pathlib import Path

from hexrotor_control.tools.margins.axes import AXES
from hexrotor_control.tools.margins.report import cell, write
from hexrotor_control.tools.margins.search import search
from hexrotor_sim.scenarios.schema import ScenarioError


def main(argv: list[str] | None = None) -> int:
    """Entry point ``hexrotor-margins``."""
    import argparse
    import sys

    ap = argparse.ArgumentParser(prog="hexrotor-margins", description=__doc__.split("\n\n")[0])
    ap.add_argument("--params", default="paper,bounded,tuned", help="comma-separated presets (or parameter files)")
    ap.add_argument("--axes", default=",".join(AXES), help=f"comma-separated axes (default all: {', '.join(AXES)})")
    ap.add_argument("--samples", type=int, default=40, help="seeded samples per level (a multiple of 4)")
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--workers", type=int, default=2, help="processes (local), Dask workers or Ray CPUs")
    ap.add_argument("--backend", choices=("local", "dask", "ray"), default="local")
    ap.add_argument("--address", help="an existing Dask scheduler or Ray cluster")
    ap.add_argument("--report", default="docs/margins.md", help="the markdown report; figure and campaign files go to <report stem>/")
    ap.add_argument("--no-progress", action="store_true")
    a = ap.parse_args(argv)
    report = Path(a.report)
    axes = [x.strip() for x in a.axes.split(",") if x.strip()]
    unknown = [x for x in axes if x not in AXES]
    if unknown:
        print(f"error: unknown axes {unknown}; known: {', '.join(AXES)}", file=sys.stderr)
        return 2
    presets = [p.strip() for p in a.params.split(",") if p.strip()]
    try:
        margins, wall = search(
            presets, axes, a.samples, report.parent / report.stem / "campaigns", a.workers, a.backend, a.address, a.seed, progress=not a.no_progress
        )
    except (ScenarioError, ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    for m in margins:
        print(f"{m.axis:13s} {m.preset:10s} {m.pair[0]}+{m.pair[1]}: {cell(m)}")
    command = f"hexrotor-margins --params {','.join(presets)} --samples {a.samples} --workers {a.workers}" + (
        "" if a.axes == ",".join(AXES) else f" --axes {a.axes}"
    )
    for p in write(margins, report, a.samples, wall, a.workers, a.backend, command):
        print(f"written: {p}")
    print(f"{sum(m.passed.size for m in margins)} flights in {wall:.1f} s wall with {a.workers} {a.backend} worker(s)")
    return 0


if __name__ == "__main__":
    import sys

    sys.exit(main())
