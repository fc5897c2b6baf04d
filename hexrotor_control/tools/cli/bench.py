"""hexrotor-bench: performance of the core and of the node graph, as ratios measured in one run.

Writes ``docs/performance.md`` (``--out``) from what it measures; nothing in that file is
typed in. Sections (the same letters as in the file):

a. ROS-free runner: the 10 s helix with the proposed pair, and the plant alone.
b. Node graph, lockstep: step rate, real-time factor and per-step latency (odometry out ->
   that tick's motor command back at the sim), in one process (EventsExecutor and
   SingleThreadedExecutor) and one process per node.
c. The floor (:mod:`hexrotor_control.tools.bench.transport_floor`): a bare rclpy ping-pong with the graph's
   messages, same layout, same run; b / c is the graph's share of the ROS floor.
d. Wall clock: period jitter of the attitude and position loops and steps missed, 30 s.
e. Scaling: run time against scenario length (10, 60, 600 s) and memory after 60 s and
   600 s of the node graph (no recorder, no monitor).
i. The recording soak (``--soak N``, on its own): N recorded flights in each layout under load,
   the share of messages recorded, flights with any loss, whether every lockstep bag is the same.

The graph here is the four flight nodes (sim, trajectory, position, attitude); the bringup's
monitor and the recorder are left out, because they are measurement and logging, not flight.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

from hexrotor_control.tools.bench.graph_sections import bench_foxglove, check_domains, memory_probe
from hexrotor_control.tools.bench.main_job import bench_main_job, main_job_section, main_job_summary
from hexrotor_control.tools.bench.report import NOTES_HEADING, _verdict, report
from hexrotor_control.tools.bench.soak import AT_ONCE, SOAK_HEADING, section_of, soak, soak_section, with_section
from hexrotor_control.tools.bench.suite import measure
from hexrotor_sim.scenarios.schema import ScenarioError


def main(argv: list[str] | None = None) -> int:
    """Entry point ``hexrotor-bench``."""
    ap = argparse.ArgumentParser(prog="hexrotor-bench", description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", help="write the report here (docs/performance.md)")
    ap.add_argument("--json", help="write the raw measurements here")
    ap.add_argument("--domain-id", type=int, default=150, help="first ROS domain id to use (each run takes its own)")
    ap.add_argument("--quick", action="store_true", help="short scaling runs (10/60 s) and a 10 s wall-clock run: a smoke test, not the report")
    ap.add_argument("--notes", help="the decision records behind the figures, linked at the end of the report (docs/performance_notes.md)")
    ap.add_argument("--memory-probe", type=float, help=argparse.SUPPRESS)
    ap.add_argument("--foxglove", action="store_true", help="only: the lockstep graph with a live Foxglove viewer against without (bench_foxglove), the ratio")
    ap.add_argument(
        "--soak", type=int, metavar="N", help="only: the recording soak (section i), N recorded flights in each layout, under load; its section into --out"
    )
    ap.add_argument(
        "--admission",
        action="store_true",
        help="only: the lockstep graph with publisher admission against without (section h), the ratio; with --out, that section of the report rewritten",
    )
    ap.add_argument("--soak-at-once", type=int, default=AT_ONCE, help="--soak: flights of each layout flown at once (each graph on a domain of its own)")
    ap.add_argument("--soak-log", help="--soak: each flight's result as JSON lines here; the flights it holds are not flown again")
    ap.add_argument("--main-job", action="store_true", help="only: the README's main job from its start to its exit, in each layout (section g), its table")
    a = ap.parse_args(argv)
    if a.notes and not Path(a.notes).is_file():
        ap.error(f"--notes: no file {a.notes}")
    if a.memory_probe is None and (why := check_domains(a.domain_id)):
        ap.error(why)
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    if a.foxglove:
        with tempfile.TemporaryDirectory() as tmp:
            fx = bench_foxglove(a.domain_id, Path(tmp), 5.0 if a.quick else 10.0)
        print(json.dumps(fx, indent=1))
        print(f"lockstep flight with a live Foxglove viewer / without: {fx['with_s']:.2f} s / {fx['without_s']:.2f} s = {fx['ratio']:.3f}")
        return 0
    if a.admission:
        from hexrotor_control.tools.bench.admission_cost import admission_section, bench_admission, replace_section

        with tempfile.TemporaryDirectory() as tmp:
            adm = bench_admission(a.domain_id, Path(tmp), 1 if a.quick else 3)
        section = admission_section(adm)
        print("\n".join(section))
        if a.out:
            out = Path(a.out)
            out.write_text(replace_section(out.read_text(encoding="utf-8") if out.exists() else "", section), encoding="utf-8")
            print(f"written: {out}")
        return 0
    if a.memory_probe:
        print(json.dumps(memory_probe(a.memory_probe, a.domain_id)))
        return 0
    if a.soak is not None:
        return _soak(a)
    if a.main_job:
        with tempfile.TemporaryDirectory() as tmp:
            mj = bench_main_job(a.domain_id + 30, Path(tmp), 1 if a.quick else 3)
        if a.json:
            Path(a.json).write_text(json.dumps(mj, indent=1), encoding="utf-8")
        rows = main_job_summary(mj)
        print("\n".join([*(f"| {t} | {v} | {_verdict(ok)} |" for t, v, ok in rows), *main_job_section(mj)]))
        return 0
    try:
        m = measure(a.domain_id, a.quick)
    except (RuntimeError, ScenarioError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    if a.notes:  # linked from the report's folder
        m["notes"] = os.path.relpath(a.notes, Path(a.out).resolve().parent if a.out else Path.cwd())
    text = report(m)
    if a.out and Path(a.out).exists():  # section i (the soak) is measured on its own: kept as it was
        kept = section_of(Path(a.out).read_text(encoding="utf-8"), SOAK_HEADING)
        text = with_section(text, SOAK_HEADING, kept, NOTES_HEADING) if kept else text
    print(text)
    if a.json:
        Path(a.json).write_text(json.dumps(m, indent=1), encoding="utf-8")
    if a.out:
        Path(a.out).parent.mkdir(parents=True, exist_ok=True)
        Path(a.out).write_text(text, encoding="utf-8")
        print(f"written: {a.out}")
    return 0


def _soak(a: argparse.Namespace) -> int:
    """``--soak N``: the recording soak, its section i printed and written into ``--out``."""
    import time

    with tempfile.TemporaryDirectory(prefix="hexrotor-soak-") as tmp:
        folder = Path(a.json).with_suffix(".flights") if a.json else Path(tmp)
        folder.mkdir(parents=True, exist_ok=True)
        m = soak(a.soak, a.domain_id, folder, Path(a.soak_log) if a.soak_log else None, at_once=a.soak_at_once)
    m["date"] = time.strftime("%Y-%m-%d")
    section = soak_section(m)
    print("\n".join(section))
    if a.json:
        Path(a.json).write_text(json.dumps(m, indent=1), encoding="utf-8")
    if a.out:
        old = Path(a.out).read_text(encoding="utf-8") if Path(a.out).exists() else "# Performance\n"
        Path(a.out).write_text(with_section(old, SOAK_HEADING, section, NOTES_HEADING), encoding="utf-8")
        print(f"written: {a.out}")
    per = m["layouts"].values()
    return 0 if per and all(s["with_loss"] == 0 for s in per) and len(m["digests"]) == 1 else 1


if __name__ == "__main__":
    sys.exit(main())
