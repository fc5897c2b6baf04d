"""Every section of ``hexrotor-bench`` in one run (:func:`measure`): the measurements its report is written from."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from hexrotor_control.tools.bench.admission_cost import bench_admission
from hexrotor_control.tools.bench.graph_sections import bench_lockstep, bench_scaling, bench_wall_clock
from hexrotor_control.tools.bench.main_job import bench_main_job
from hexrotor_control.tools.bench.measuring import machine
from hexrotor_control.tools.bench.runner_sections import bench_batch, bench_campaign, bench_core, bench_whole_run


def measure(domain: int, quick: bool = False) -> dict:
    """Sections a-g measured on ROS domains from ``domain`` (``quick``: short runs, a smoke test); progress on stdout.

    Section a is measured again at the end and the faster kept: on a shared machine a slow
    spell at the start would otherwise decide it.
    """
    t0 = time.monotonic()
    m: dict = {"machine": machine(), "date": time.strftime("%Y-%m-%d")}
    print("a. core", flush=True)
    m["core"] = bench_core()
    print(f"  runner {m['core']['runner_rtf']:.0f}x real time, plant alone {m['core']['plant_rtf']:.0f}x", flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        print("b, c. lockstep graph and floor", flush=True)
        m["lockstep"] = bench_lockstep(domain, Path(tmp))
        print("h. publisher admission, on against off", flush=True)
        m["admission"] = bench_admission(domain + 40, Path(tmp), 1 if quick else 3)
        print(f"  on / off {m['admission']['ratio']:.3f}", flush=True)
        print("g. the main job, start to exit", flush=True)
        m["main_job"] = bench_main_job(domain + 30, Path(tmp), 1 if quick else 3)
        print("d. wall clock", flush=True)
        m["wall_idle"] = bench_wall_clock(domain + 11, Path(tmp), 10.0 if quick else 30.0, keep_awake=False)
        m["wall"] = bench_wall_clock(domain + 10, Path(tmp), 10.0 if quick else 30.0)
    print("f. campaigns", flush=True)
    m["batch"] = bench_batch(200 if quick else 1000)
    print(f"  batched {m['batch']['batched_vs']:.0f} vehicle-s/s, one at a time {m['batch']['single_vs']:.0f} ({m['batch']['ratio']:.1f}x)", flush=True)
    m["campaign"] = bench_campaign(2)
    print(f"  on 2 workers {m['campaign']['compiled_vs']:.0f} vehicle-s/s, the Python loop {m['campaign']['python_vs']:.0f}", flush=True)
    m["whole_run"] = bench_whole_run(60.0 if quick else 600.0)
    print(f"  hexrotor-run whole process {m['whole_run']['compiled_rtf']:.0f}x real time, --loop python {m['whole_run']['python_rtf']:.0f}x", flush=True)
    print("e. scaling", flush=True)
    m["scaling"] = bench_scaling(domain + 20, (10.0, 60.0) if quick else (10.0, 60.0, 600.0), (10.0, 60.0) if quick else (60.0, 600.0))
    # the core once more at the end: on a shared machine a slow spell at the start would otherwise decide section a
    late = bench_core()
    for key in ("runner", "plant"):
        if late[f"{key}_s"] < m["core"][f"{key}_s"]:
            for k in [k for k in late if k.startswith(key)]:
                m["core"][k] = late[k]
    m["bench_s"] = time.monotonic() - t0
    return m
