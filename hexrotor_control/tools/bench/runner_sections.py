"""The benchmark's ROS-free sections: a. core (the runner, the plant alone, whole ``hexrotor-run`` processes), f. campaigns."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from hexrotor_control.laws.loops import LoopConfig
from hexrotor_control.tools.bench.measuring import best_of
from hexrotor_sim.scenarios.schema import load


# ------------------------------------------------------------------- a. core
def bench_core(repeats: int = 5) -> dict[str, float]:
    """The runner on the 10 s helix (proposed pair) and the plant alone, best of ``repeats``."""
    from hexrotor_control.runner.run import simulate
    from hexrotor_sim.plant.vehicle import SimulatedVehicle

    sc = load("helix")
    cfg = LoopConfig.from_file("bounded", "ta_smrc", "ga_stsmc")
    res = simulate(sc, cfg)  # warm-up: compiles the kernels (cached on disk after the first run)
    if not res.ok:
        raise RuntimeError(f"helix run failed: {res.status}")
    simulate(sc, cfg, compiled=False)
    # the compiled loop and the Python loop (compiled=False) alternate, so a slow spell falls on both
    fast, slow = [], []
    for i in range(repeats):
        fast.append(best_of(1, lambda: simulate(sc, cfg)))
        if i < 3:
            slow.append(best_of(1, lambda: simulate(sc, cfg, compiled=False)))
    runner, python = min(fast), min(slow)

    def plant_only() -> None:
        veh = SimulatedVehicle(sc, cfg.attitude_rate)
        cmd = np.full(6, veh.plant.airframe.hover_speed)
        for _ in range(veh.ticks):
            veh.apply(cmd)

    plant_only()
    plant = best_of(repeats, plant_only)
    steps = sc.duration / 1e-3
    return {
        "duration": sc.duration,
        "runner_s": runner,
        "runner_rtf": sc.duration / runner,
        "runner_steps_per_s": steps / runner,
        "runner_ticks_per_s": sc.duration * cfg.attitude_rate / runner,
        "runner_python_s": python,
        "runner_python_rtf": sc.duration / python,
        "runner_python_steps_per_s": steps / python,
        "plant_s": plant,
        "plant_rtf": sc.duration / plant,
        "plant_steps_per_s": steps / plant,
        "pos_max_x": res.metrics["pos_max_x"],
    }


def bench_whole_run(duration: float = 600.0, repeats: int = 3) -> dict:
    """``hexrotor-run`` on the helix flown ``duration`` s, as whole processes (imports, loading the compiled kernels from the disk cache, scoring).

    The compiled loop and the Python one (``--loop python``) alternate; best of ``repeats``
    (of 2 for the Python loop); a first run warms the disk cache.
    """
    exe = str(Path(sys.executable).parent / "hexrotor-run")
    cmd = [exe, "--scenario", "helix", "--duration", f"{duration:g}"]

    def wall(*extra: str) -> float:
        t = time.perf_counter()
        subprocess.run([*cmd, *extra], check=True, capture_output=True)
        return time.perf_counter() - t

    wall()
    fast, slow = [], []
    for i in range(repeats):
        fast.append(wall())
        if i < 2:
            slow.append(wall("--loop", "python"))
    return {"duration": duration, "compiled_s": min(fast), "python_s": min(slow), "compiled_rtf": duration / min(fast), "python_rtf": duration / min(slow)}


def bench_campaign(workers: int = 2) -> dict:
    """The shipped campaign as ``hexrotor-campaign helix_uncertainty --workers 2`` runs it (:func:`hexrotor_control.runner.campaign.run`).

    Every sample with every pair on a process pool of ``workers``, building the scenarios
    included; vehicle-seconds per wall second. The compiled loop, the Python loop, the compiled
    loop again (the best of the two compiled runs); their rows compared (equal: the same results).
    """
    from hexrotor_control.runner import campaign as cp
    from hexrotor_control.runner.campaign_spec import load_campaign
    from hexrotor_control.tools.run_config import resolve_campaign

    camp = load_campaign("helix_uncertainty")
    vs = camp.spec.samples * len(camp.spec.pairs) * camp.scenario(0).duration

    def timed(compiled: bool) -> tuple[float, list[str]]:
        t = time.perf_counter()
        loaded, flown = resolve_campaign(camp.path)  # as hexrotor-campaign does, in the timed run
        rows = cp.run(loaded, flown, workers, "local", False, None, compiled)
        return time.perf_counter() - t, [repr(r) for r in rows]

    a, rows_a = timed(True)
    p, rows_p = timed(False)
    b, rows_b = timed(True)
    return {
        "workers": workers,
        "vehicle_s": vs,
        "compiled_s": min(a, b),
        "python_s": p,
        "compiled_vs": vs / min(a, b),
        "python_vs": vs / p,
        "same_rows": rows_a == rows_p == rows_b,
    }


# ------------------------------------------------------------ f. campaigns
def bench_batch(samples: int = 1000, single: int = 40, batch_size: int = 250, passes: int = 2) -> dict:
    """Vehicle-seconds per wall second of the shipped helix campaign: batched (``samples``) against one at a time (``single``).

    Both fly the same prepared scenarios with the proposed pair, in this process; building the
    scenarios (parsing their expressions) is timed apart, as it is the same work for both. The
    two are interleaved batch by batch (``single / batches`` samples of a batch one at a time,
    then the batch), so a slow spell of the machine falls on both; each is the best of
    ``passes`` passes, batch by batch.
    """
    from hexrotor_control.runner.batch import simulate_batch
    from hexrotor_control.runner.campaign_spec import load_campaign
    from hexrotor_control.runner.run import simulate

    camp = load_campaign("helix_uncertainty")
    cfg = LoopConfig.from_file(camp.spec.params, "ta_smrc", "ga_stsmc")
    t = time.perf_counter()
    scenarios = [camp.scenario(i) for i in range(samples)]
    build = (time.perf_counter() - t) / samples
    dur = scenarios[0].duration
    simulate_batch(scenarios[:2], cfg)  # warm-up
    chunks = [scenarios[a : a + batch_size] for a in range(0, samples, batch_size)]
    per = max(1, single // len(chunks))
    one = [float("inf")] * len(chunks)
    many = [float("inf")] * len(chunks)
    for _ in range(passes):
        for i, c in enumerate(chunks):
            t = time.perf_counter()
            for sc in c[:per]:
                simulate(sc, cfg)
            one[i] = min(one[i], time.perf_counter() - t)
            t = time.perf_counter()
            simulate_batch(c, cfg)
            many[i] = min(many[i], time.perf_counter() - t)
    flown = sum(len(c[:per]) for c in chunks)
    single_vs = flown * dur / sum(one)
    batched_vs = samples * dur / sum(many)
    pairs = [(len(c) / m) / (len(c[:per]) / o) for c, o, m in zip(chunks, one, many)]
    return {
        "samples": samples,
        "single_samples": flown,
        "batch_size": batch_size,
        "passes": passes,
        "duration": dur,
        "build_ms": build * 1000,
        "single_vs": single_vs,
        "batched_vs": batched_vs,
        "batched_s": sum(many),
        "ratio": batched_vs / single_vs,
        "ratio_per_batch": pairs,
    }
