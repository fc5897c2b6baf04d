"""The benchmark of the README's main job (section g of ``hexrotor-bench``): its bringup command from start to exit, in both layouts."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

# ------------------------------------------------------------- g. the main job
#: The README's main job (Quick start 1) after set-up, as its bringup command has it, less where it records
MAIN_JOB = ("--params", "tuned")
#: The layouts the main job is timed in: all nodes in one process on one executor (the default and the README's, like a
#: ROS 2 component container), and one process per node
MAIN_JOB_LAYOUTS: dict[str, tuple[str, ...]] = {"single process": (), "multi-process": ("--multi-process",)}
#: The targets for the main job: simulated time / wall time from its start to its exit, start-up to the first tick (s)
MAIN_JOB_RTF, MAIN_JOB_FIRST_TICK_S = 1.5, 1.5


def main_job_command(layout: str, record: Path, domain: int, timing: Path) -> list[str]:
    """The README's main job in ``layout`` (``hexrotor-bringup``, the console script a user runs), recording into ``record``, its phases to ``timing``."""
    script = Path(sys.executable).with_name("hexrotor-bringup")
    head = [str(script)] if script.exists() else [sys.executable, "-m", "hexrotor_control.tools.cli.bringup"]
    return [*head, *MAIN_JOB, *MAIN_JOB_LAYOUTS[layout], "--record", str(record), "--domain-id", str(domain), "--timing-json", str(timing)]


def compile_package() -> None:
    """The package's bytecode written into its ``__pycache__`` folders (``compileall``), as a user's first run leaves it.

    Python writes a module's bytecode the first time it imports it, unless
    ``PYTHONDONTWRITEBYTECODE`` is set, as it is on the benchmark's machine: there every process
    of every run compiled the package's own modules from source again (about 60 in each of the
    main job's four processes, 0.04-0.05 s of CPU each). The libraries' bytecode came with their
    installation; an editable install of the package has none until it is imported or compiled.
    """
    import compileall

    for pkg in ("hexrotor_control", "hexrotor_sim"):
        compileall.compile_dir(str(Path(__file__).resolve().parents[3] / pkg), quiet=1)


def bench_main_job(domain: int, folder: Path, repeats: int = 3) -> dict:
    """The README's main job from its start to its exit, as a user runs it (recorded, figures drawn), in each layout in turns.

    The wall time is taken from outside, from starting the command to its exit (the
    interpreter's start and teardown included); the phases come from the bringup's own
    ``--timing-json``. Per layout: every run, and the fastest. The package's bytecode is
    compiled first (:func:`compile_package`), as numba's kernels are cached.
    """
    env = dict(os.environ)
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    compile_package()
    runs: dict[str, list[dict]] = {layout: [] for layout in MAIN_JOB_LAYOUTS}
    for r in range(repeats):
        for i, layout in enumerate(MAIN_JOB_LAYOUTS):
            record, timing = folder / f"main_job_{r}_{i}", folder / f"main_job_{r}_{i}.json"
            cmd = main_job_command(layout, record, domain + i, timing)
            t0 = time.monotonic()
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=900, env=env)
            wall = time.monotonic() - t0
            if p.returncode != 0:
                raise RuntimeError(f"main job ({layout}) exited with code {p.returncode}:\n{(p.stdout + p.stderr)[-2000:]}")
            doc = json.loads(timing.read_text(encoding="utf-8"))
            doc["wall_s"] = wall
            doc["rtf"] = doc["sim_s"] / wall
            doc["figures"] = sum(line.startswith("figure: ") for line in p.stdout.splitlines())
            runs[layout].append(doc)
            first, flight = doc["first_tick_s"], doc["flight_s"]
            print(f"  {layout:14s} {wall:6.2f} s start to exit ({doc['rtf']:.2f}x), first tick {first:.2f} s, flight {flight:.2f} s", flush=True)
    return {layout: {"runs": docs, "best": min(docs, key=lambda d: d["wall_s"])} for layout, docs in runs.items()}


def main_job_summary(main_job: dict) -> list[tuple[str, str, bool]]:
    """The report's summary rows for the main job: (target, measured, met)."""
    rows = []
    for layout, res in main_job.items():
        b = res["best"]
        rtfs = ", ".join(f"{d['rtf']:.2f}x" for d in res["runs"])
        measured = f"{b['rtf']:.2f}x ({b['wall_s']:.2f} s; runs {rtfs})"
        rows.append((f"main job ({layout}), start to exit: >= {MAIN_JOB_RTF:g}x real time", measured, b["rtf"] >= MAIN_JOB_RTF))
        first = b["first_tick_s"]
        rows.append((f"main job ({layout}): start-up to the first tick <= {MAIN_JOB_FIRST_TICK_S:g} s", f"{first:.2f} s", first <= MAIN_JOB_FIRST_TICK_S))
    return rows


def main_job_section(main_job: dict) -> list[str]:
    """The report's section g: the main job, start to exit, per layout, and the phases of each layout's fastest run."""
    layouts = list(main_job)
    cmd = " ".join(["hexrotor-bringup", *MAIN_JOB, "--record", "bags/"])
    lines = [
        "",
        "## g. The main job, from its start to its exit",
        "",
        f"The README's main job after set-up (`{cmd}`: every node in one process; `--multi-process`: one process per node), run as a user runs it: "
        "the console script started, the 10 s helix flown in lockstep, recorded, the metrics table printed, the figures drawn from the bag, "
        "the process exited. The wall time is taken from outside the command; the phases are the bringup's own (`--timing`). "
        f"The layouts alternate, {len(main_job[layouts[0]]['runs'])} runs each; the figures are each layout's fastest run.",
        "",
        "| layout | start to exit (s) | simulated / wall | start-up to the first tick (s) | flight (s) | after the flight (s) | figures |",
        "|---|---|---|---|---|---|---|",
    ]
    for layout in layouts:
        b = main_job[layout]["best"]
        after = b["wall_s"] - b["first_tick_s"] - b["flight_s"]
        flight = f"{b['flight_s']:.2f} ({b['sim_s'] / b['flight_s']:.2f}x)"
        lines.append(f"| {layout} | {b['wall_s']:.2f} | {b['rtf']:.2f}x | {b['first_tick_s']:.2f} | {flight} | {after:.2f} | {b['figures']} |")
    lines += ["", "Phases of each layout's fastest run (s from the command's start):", ""]
    lines += ["| phase | " + " | ".join(layouts) + " |", "|---|" + "---|" * len(layouts)]
    took: dict[str, dict[str, float]] = {}
    start: dict[str, float] = {}
    for layout in layouts:
        for ph in main_job[layout]["best"]["phases"]:
            took.setdefault(ph["phase"], {})[layout] = ph["took_s"]
            start[ph["phase"]] = min(start.get(ph["phase"], ph["from_s"]), ph["from_s"])
    for phase, per in sorted(took.items(), key=lambda kv: start[kv[0]]):  # in the order they happen
        lines.append(f"| {phase} | " + " | ".join(f"{per[lay]:.3f}" if lay in per else "-" for lay in layouts) + " |")
    ends = " | ".join(f"{main_job[lay]['best']['wall_s'] - main_job[lay]['best']['total_s']:.3f}" for lay in layouts)
    lines.append(f"| interpreter's exit (after the last phase, measured from outside) | {ends} |")
    return lines
