"""hexrotor-bench: performance of the core and of the node graph, as ratios measured in one run.

Writes ``docs/performance.md`` (``--out``) from what it measures; nothing in that file is
typed in. Sections (the same letters as in the file):

a. ROS-free runner: the 10 s helix with the proposed pair, and the plant alone.
b. Node graph, lockstep: step rate, real-time factor and per-step latency (odometry out ->
   that tick's motor command back at the sim), in one process (EventsExecutor and
   SingleThreadedExecutor) and one process per node.
c. The floor (:mod:`hexrotor_control.floor`): a bare rclpy ping-pong with the graph's
   messages, same layout, same run; b / c is the graph's share of the ROS floor.
d. Wall clock: period jitter of the attitude and position loops and steps missed, 30 s.
e. Scaling: run time against scenario length (10, 60, 600 s) and memory after 60 s and
   600 s of the node graph (no recorder, no monitor).

The graph here is the four flight nodes (sim, trajectory, position, attitude); the bringup's
monitor and the recorder are left out, because they are measurement and logging, not flight.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
from importlib import metadata
from pathlib import Path

import numpy as np
import yaml

from hexrotor_control.loops import LoopConfig
from hexrotor_control.nodes.common import freeze_heap
from hexrotor_sim.scenario import ScenarioError, load, scenario_dir

#: Messages per topic the graph and the floor may differ by, besides one per start-up re-send of tick 0.
START_UP_MESSAGES = 10

TARGETS = {
    "runner_rtf": 50.0,
    "single_floor_share": 0.5,
    "single_rtf": 3.0,
    "multi_rtf": 2.0,
    "jitter_p99_us": 1000.0,
    "memory_growth": 0.10,
    "batch_ratio": 20.0,
}


# --------------------------------------------------------------------- helpers
def machine() -> dict[str, str]:
    """What the figures were measured on."""
    cpu = platform.processor() or "?"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass

    def ver(name: str) -> str:
        try:
            return metadata.version(name)
        except metadata.PackageNotFoundError:
            return "-"

    try:
        from rclpy.utilities import get_rmw_implementation_identifier

        rmw = get_rmw_implementation_identifier()
    except Exception:  # noqa: BLE001 - no ROS here: reported, not fatal
        rmw = "-"
    return {
        "cpu": cpu,
        "cores": str(os.cpu_count()),
        "os": f"{platform.system()} {platform.release()}",
        "python": platform.python_version(),
        "numpy": ver("numpy"),
        "numba": ver("numba"),
        "rclpy": ver("ros-jazzy-rclpy"),
        "rmw": rmw,
    }


def scenario_file(folder: Path, duration: float, base: str = "helix") -> str:
    """The shipped ``base`` scenario with another duration, written into ``folder``."""
    data = yaml.safe_load((scenario_dir() / f"{base}.yaml").read_text(encoding="utf-8"))
    data["name"] = f"{base}_{duration:g}s"
    data["duration"] = float(duration)
    path = folder / f"{data['name']}.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    load(path)
    return str(path)


def rss_mb() -> float:
    """Resident memory of this process now, MB."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def best_of(n: int, fn) -> float:  # noqa: ANN001
    """Smallest wall time of ``n`` calls of ``fn``, s."""
    best = float("inf")
    for _ in range(n):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


# ------------------------------------------------------------------- a. core
def bench_core(repeats: int = 5) -> dict[str, float]:
    """The runner on the 10 s helix (proposed pair) and the plant alone, best of ``repeats``."""
    from hexrotor_sim.run import simulate
    from hexrotor_sim.vehicle import SimulatedVehicle

    sc = load("helix")
    cfg = LoopConfig.from_file("bounded", "ta_smrc", "ga_stsmc")
    res = simulate(sc, cfg)  # warm-up: compiles the kernels (cached on disk after the first run)
    if not res.ok:
        raise RuntimeError(f"helix run failed: {res.status}")
    runner = best_of(repeats, lambda: simulate(sc, cfg))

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
        "plant_s": plant,
        "plant_rtf": sc.duration / plant,
        "plant_steps_per_s": steps / plant,
        "pos_max_x": res.metrics["pos_max_x"],
    }


# --------------------------------------------------------- b, c. node graph
def _graph_spec(scenario: str, lockstep: bool = True):  # noqa: ANN202
    from .bringup import GraphSpec

    return GraphSpec(scenario, "ta_smrc", "ga_stsmc", "bounded", lockstep=lockstep, monitor=False)


def graph_in_process(scenario: str, executor: str, domain_id: int, lockstep: bool = True, context=None) -> list[dict]:  # noqa: ANN001
    """The four flight nodes in this process on one executor (of ``context``, else a new one); their stats."""
    import rclpy
    from rclpy.context import Context

    from .bringup import InProcessGraph

    ctx = context
    if ctx is None:
        ctx = Context()
        rclpy.init(context=ctx, domain_id=domain_id)
    graph = InProcessGraph([_graph_spec(scenario, lockstep)], ctx, executor, monitor=False)
    try:
        if not graph.spin_until_done(timeout=1800.0):
            raise RuntimeError("the graph did not finish")
        if graph.sims[0].failure:
            raise RuntimeError(graph.sims[0].failure)
        return graph.stats()
    finally:
        graph.close()
        if context is None:
            rclpy.shutdown(context=ctx)


def _processes(
    commands: dict[str, list[str]],
    domain_id: int,
    stats: dict[str, Path],
    timeout: float,
    nice: dict[str, int] | None = None,
    cpus: dict[str, set[int] | None] | None = None,
) -> list[dict]:
    """Start one process per command (``nice``, ``cpus``: by name, as the bringup places them); wait for ``sim`` to exit, stop the rest; their stats files."""
    from .bringup import start_process, stop

    nice, cpus = nice or {}, cpus or {}
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id))
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    procs = {
        name: start_process(cmd, env, nice.get(name, 0), cpus.get(name), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE) for name, cmd in commands.items()
    }
    try:
        rc = procs["sim"].wait(timeout=timeout)
    finally:
        stop(procs)
    if rc != 0:
        err = procs["sim"].stderr.read().decode(errors="replace")[-2000:]
        raise RuntimeError(f"sim process exited with code {rc}: {err}")
    return [json.loads(f.read_text(encoding="utf-8")) for f in stats.values() if f.exists()]


def graph_multiprocess(scenario: str, domain_id: int, lockstep: bool = True, timeout: float = 1800.0, keep_awake: bool = True) -> list[dict]:
    """The four flight nodes, one process each (as ``ros2 run`` starts them, placed as the bringup places them); their stats."""
    from .bringup import awake_command

    spec = _graph_spec(scenario, lockstep)
    spec.keep_awake = keep_awake
    key = {n: "sim" if n == "sim_node" else n for n in spec.nodes()}
    commands = {key[n]: [sys.executable, "-m", f"hexrotor_control.nodes.{n}", *spec.ros_args(n)] for n in spec.nodes()}
    cpus = {key[n]: spec.cpus(n) for n in spec.nodes()}
    awake = spec.awake_cpus()
    if awake:
        commands["awake"], cpus["awake"] = awake_command(), awake
    stats = {n: spec.stats_file(n) for n in spec.nodes()}
    return _processes(commands, domain_id, stats, timeout, {key[n]: spec.niceness(n) for n in spec.nodes()}, cpus)


def floor_multiprocess(ticks: int, domain_id: int, folder: Path, timeout: float = 600.0) -> list[dict]:
    """The floor, one process per role."""
    from .floor import ROLES

    stats = {r: folder / f"floor_{r}.json" for r in ROLES}
    commands = {r: [sys.executable, "-m", "hexrotor_control.floor", r, "--ticks", str(ticks), "--stats", str(stats[r])] for r in ROLES}
    return _processes(commands, domain_id, stats, timeout)


def floor_in_process(ticks: int, executor: str, domain_id: int) -> list[dict]:
    """The floor's four nodes in this process on one executor."""
    import rclpy
    from rclpy.context import Context

    from .floor import run_in_process

    freeze_heap()
    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    try:
        return run_in_process(ctx, executor, ticks)
    finally:
        rclpy.shutdown(context=ctx)


def _sim_timing(stats: list[dict]) -> dict:
    from .bringup import sim_timing

    timing = sim_timing(stats)
    if not timing:
        raise RuntimeError("no sim timing in the stats")
    return timing


def per_step_counts(stats: list[dict], ticks: int) -> dict[str, float]:
    """Messages published per tick, per topic (latched and one-off topics left out)."""
    out: dict[str, float] = {}
    for st in stats:
        for topic, n in st.get("published", {}).items():
            if topic.endswith("reference_path"):
                continue
            out[topic] = out.get(topic, 0) + n / ticks
    return out


def step_figures(stats: list[dict], rate: float) -> dict[str, float]:
    """Step rate (ticks/s after start-up), real-time factor and latency percentiles of one run."""
    tm = _sim_timing(stats)
    steps_per_s = tm["steady_ticks"] / tm["steady_s"]
    lat = tm["latency"]
    return {
        "steps_per_s": steps_per_s,
        "rtf": steps_per_s / rate,
        "p50_us": lat["p50_us"],
        "p99_us": lat["p99_us"],
        "max_us": lat["max_us"],
        "ticks": tm["ticks"],
    }


def bench_lockstep(domain: int, folder: Path, repeats: int = 5) -> list[dict]:
    """Graph and floor in each layout, back to back, ``repeats`` times.

    The figures of each are its fastest run; the share is the median of the ``repeats``
    back-to-back pairs' ratios. This shared VM has fast and slow spells lasting seconds to
    minutes, and the fastest of each side can come from different spells (the floor, whose
    runs are shorter, the more so): a pair run back to back shares its spell.
    """
    rate = LoopConfig.from_file("bounded").attitude_rate
    sc = load("helix")
    ticks = round(sc.duration * rate)
    rows = []
    for i, layout in enumerate(("events", "single", "multi")):
        runs = []
        for r in range(repeats):  # graph and floor alternate
            d = domain + 2 * (i * repeats + r)
            if layout == "multi":
                runs.append((graph_multiprocess("helix", d), floor_multiprocess(ticks, d + 1, folder)))
            else:
                runs.append((graph_in_process("helix", layout, d), floor_in_process(ticks, layout, d + 1)))
        g = max((gr for gr, _ in runs), key=lambda st: step_figures(st, rate)["steps_per_s"])
        f = max((fl for _, fl in runs), key=lambda st: step_figures(st, rate)["steps_per_s"])
        gf, ff = step_figures(g, rate), step_figures(f, rate)
        gc, fc = per_step_counts(g, ticks), per_step_counts(f, ticks)
        # equal but for start-up: until every node is up, the sims re-send tick 0 and the nodes replay their answers,
        # at most one message per topic for each re-send of either sim
        diff = max((abs(gc[t] - fc.get(t, 0.0)) * ticks for t in gc), default=0.0)
        resends = _sim_timing(g).get("resends", 0) + _sim_timing(f).get("resends", 0)
        same = set(gc) == set(fc) and diff <= resends + START_UP_MESSAGES
        pairs = sorted(step_figures(gr, rate)["steps_per_s"] / step_figures(fl, rate)["steps_per_s"] for gr, fl in runs)
        share = float(np.median(pairs))
        rows.append(
            {
                "layout": layout,
                "graph": gf,
                "floor": ff,
                "share": share,
                "pair_shares": pairs,
                "same_messages": same,
                "count_diff": diff,
                "messages_per_step": sum(gc.values()),
            }
        )
        print(
            f"  {layout:7s} graph {gf['steps_per_s']:7.0f} steps/s ({gf['rtf']:.2f}x)  floor {ff['steps_per_s']:7.0f} steps/s  "
            f"share {share:.2f} (pairs {pairs[0]:.2f}-{pairs[-1]:.2f})",
            flush=True,
        )
    return rows


# --------------------------------------------------------------- d. wall clock
def cpu_times() -> list[int] | None:
    """The machine's CPU time counters (``/proc/stat`` first line: user nice system idle iowait irq softirq steal), None off Linux."""
    try:
        with open("/proc/stat", encoding="ascii") as f:
            return [int(x) for x in f.readline().split()[1:9]]
    except (OSError, ValueError):
        return None


def bench_wall_clock(domain: int, folder: Path, duration: float = 30.0, keep_awake: bool = True) -> dict:
    """The graph on the wall clock (one process per node, as the bringup runs it) for ``duration`` s.

    ``keep_awake``: with the chain's CPU kept out of idle (the bringup's default,
    :meth:`~hexrotor_control.bringup.GraphSpec.awake_cpus`), or not (``--no-keep-cpu-awake``).
    Also the share of the machine's CPU time the hypervisor took (``steal``) during the run: on
    a shared virtual machine it stops a process for milliseconds at a time, which no code can hide.
    """
    before = cpu_times()
    stats = graph_multiprocess(scenario_file(folder, duration), domain, lockstep=False, keep_awake=keep_awake)
    after = cpu_times()
    out = {"duration": duration, "keep_awake": keep_awake, "sim": _sim_timing(stats)}
    if before and after:
        d = [b - a for a, b in zip(before, after)]
        out["steal_pct"] = 100.0 * d[7] / max(sum(d), 1)
    for st in stats:
        name = st["node"].strip("/")
        if "period" in st.get("timing", {}):
            out[name] = st["timing"]["period"]
    return out


def _jitter(wall: dict) -> dict:
    return wall.get("attitude_node", {}).get("jitter", {})


def _steal(wall: dict) -> str:
    return f" (steal {wall['steal_pct']:.1f} %)" if "steal_pct" in wall else ""


def _missed(wall: dict) -> int:
    """Steps missed in a wall-clock run: ticks the loops skipped and ticks the sim integrated without their command."""
    return wall["sim"]["late_commands"] + sum(wall.get(n, {}).get("missed", 0) for n in ("attitude_node", "position_node"))


def _sim_line(wall: dict) -> str:
    s = wall["sim"]
    lat = s["latency"]
    waited, wait, tl = s.get("waited_ticks", 0), s.get("wait", {}), s.get("timer_late")
    p50, wmax = wait.get("p50_us", 0.0), wait.get("max_us", 0.0)
    waits = f"{waited} waited past their timer for a command that came within the grace (wait p50 / max {p50:.0f} / {wmax:.0f} us)"
    return (
        f"{s['ticks']} ticks, {s['late_commands']} integrated before their command arrived; "
        + (f"{waits}; " if waited else "none waited past its timer; ")
        + f"command latency p50 / p99 / max {lat['p50_us']:.0f} / {lat['p99_us']:.0f} / {lat['max_us']:.0f} us."
        + (f" The sim's tick timer ran p50 / p99 / max {tl['p50_us']:.0f} / {tl['p99_us']:.0f} / {tl['max_us']:.0f} us after its deadline." if tl else "")
        + (f" The hypervisor took {wall['steal_pct']:.1f} % of the machine's CPU time during the run (steal, /proc/stat)." if "steal_pct" in wall else "")
    )


# ----------------------------------------------------------------- e. scaling
def memory_probe(duration: float, domain_id: int) -> dict:
    """In a fresh process: the in-process graph (events) for ``duration`` s; RSS before and after, MB."""
    with tempfile.TemporaryDirectory() as tmp:
        path = scenario_file(Path(tmp), duration)
        import rclpy  # noqa: F401 - import cost is not part of the flight

        from .bringup import InProcessGraph  # noqa: F401

        before = rss_mb()
        t = time.perf_counter()
        stats = graph_in_process(path, "events", domain_id)
        wall = time.perf_counter() - t
        return {"duration": duration, "rss_before_mb": before, "rss_after_mb": rss_mb(), "wall_s": wall, "steady": step_figures(stats, 250.0)}


def bench_scaling(domain: int, lengths: tuple[float, ...], memory_lengths: tuple[float, ...]) -> dict:
    """Runner wall time per length; graph memory per length (each in its own process)."""
    from hexrotor_sim.run import simulate

    cfg = LoopConfig.from_file("bounded", "ta_smrc", "ga_stsmc")
    runner = []
    with tempfile.TemporaryDirectory() as tmp:
        scs = [load(scenario_file(Path(tmp), d)) for d in lengths]
        simulate(scs[0], cfg, duration=1.0)
        best = [float("inf")] * len(lengths)
        for _ in range(3):  # the lengths interleaved, so a slow spell of the machine does not land on one of them
            for i, sc in enumerate(scs):
                best[i] = min(best[i], best_of(1, lambda sc=sc: simulate(sc, cfg)))
        for d, wall in zip(lengths, best):
            runner.append({"duration": d, "wall_s": wall, "us_per_sim_s": wall / d * 1e6})
            print(f"  runner {d:6.0f} s: {wall:.2f} s wall", flush=True)
    memory = []
    for i, d in enumerate(memory_lengths):
        out = subprocess.run(
            [sys.executable, "-m", "hexrotor_control.bench", "--memory-probe", str(d), "--domain-id", str(domain + i)],
            capture_output=True,
            text=True,
            check=False,
        )
        if out.returncode != 0:
            raise RuntimeError(f"memory probe ({d} s) failed: {out.stderr[-2000:]}")
        memory.append(json.loads(out.stdout.strip().splitlines()[-1]))
        print(f"  graph  {d:6.0f} s: {memory[-1]['rss_after_mb']:.1f} MB after, {memory[-1]['wall_s']:.1f} s wall", flush=True)
    return {"runner": runner, "memory": memory}


# ------------------------------------------------------------ f. campaigns
def bench_batch(samples: int = 1000, single: int = 40, batch_size: int = 250, passes: int = 2) -> dict:
    """Vehicle-seconds per wall second of the shipped helix campaign: batched (``samples``) against one at a time (``single``).

    Both fly the same prepared scenarios with the proposed pair, in this process; building the
    scenarios (parsing their expressions) is timed apart, as it is the same work for both. The
    two are interleaved batch by batch (``single / batches`` samples of a batch one at a time,
    then the batch), so a slow spell of the machine falls on both; each is the best of
    ``passes`` passes, batch by batch.
    """
    from hexrotor_sim.batch import simulate_batch
    from hexrotor_sim.campaign import load_campaign
    from hexrotor_sim.run import simulate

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


# --------------------------------------------------------------------- report
def _verdict(ok: bool) -> str:
    return "met" if ok else "**not met**"


def report(m: dict) -> str:
    """``docs/performance.md`` from the measurements."""
    mc, core, rows, wall, sc = m["machine"], m["core"], m["lockstep"], m["wall"], m["scaling"]
    by = {r["layout"]: r for r in rows}
    lines = [
        "# Performance",
        "",
        f"Generated by `hexrotor-bench --out docs/performance.md` ({m['date']}, {m['bench_s']:.0f} s); every figure below is its output. Targets: issue 6.",
        "",
        "Machine: " + ", ".join(f"{k} {v}" for k, v in mc.items()) + ".",
        "",
        "## Summary",
        "",
        "| target | measured | verdict |",
        "|---|---|---|",
    ]
    mem = sc["memory"]
    growth = mem[-1]["rss_after_mb"] / mem[0]["rss_after_mb"] - 1.0
    jit = _jitter(wall)
    missed = _missed(wall)
    idle = m.get("wall_idle")
    without = f"; without it: p99 {_jitter(idle).get('p99_us', float('nan')):.0f} us, {_missed(idle)} missed" if idle else ""
    summary = [
        ("ROS-free helix, proposed pair, 1 ms plant step: >= 50x real time", f"{core['runner_rtf']:.0f}x", core["runner_rtf"] >= TARGETS["runner_rtf"]),
        (
            "lockstep, one process: >= 50 % of the floor's step rate",
            f"{by['events']['share']:.0%} (EventsExecutor), {by['single']['share']:.0%} (SingleThreadedExecutor)",
            min(by["events"]["share"], by["single"]["share"]) >= TARGETS["single_floor_share"],
        ),
        (
            "lockstep, one process: >= 3x real time",
            f"{by['events']['graph']['rtf']:.2f}x (EventsExecutor)",
            by["events"]["graph"]["rtf"] >= TARGETS["single_rtf"],
        ),
        ("lockstep, one process per node: >= 2x real time", f"{by['multi']['graph']['rtf']:.2f}x", by["multi"]["graph"]["rtf"] >= TARGETS["multi_rtf"]),
        (
            f"wall clock: attitude period jitter p99 < 1 ms, no step missed ({wall['duration']:.0f} s)",
            f"p99 {jit.get('p99_us', float('nan')):.0f} us, {missed} missed, CPU kept awake{without}" + _steal(wall),
            jit.get("p99_us", float("inf")) < TARGETS["jitter_p99_us"] and missed == 0,
        ),
        (
            f"memory after {mem[-1]['duration']:.0f} s within 10 % of after {mem[0]['duration']:.0f} s",
            f"{mem[0]['rss_after_mb']:.1f} -> {mem[-1]['rss_after_mb']:.1f} MB ({growth:+.1%})",
            abs(growth) <= TARGETS["memory_growth"],
        ),
    ]
    if "batch" in m:
        bt = m["batch"]
        summary.append(
            (
                f"campaign: batched >= 20x one at a time in vehicle-s per wall s (N = {bt['samples']})",
                f"{bt['ratio']:.1f}x",
                bt["ratio"] >= TARGETS["batch_ratio"],
            )
        )
    lines += [f"| {a} | {b} | {_verdict(c)} |" for a, b, c in summary]
    lines += [
        "",
        "## a. ROS-free runner",
        "",
        f"The {core['duration']:.0f} s helix, TA-SMRC + GA-STSMC, 1 ms plant step, 250 Hz attitude and 50 Hz position loops "
        "(`hexrotor-run --scenario helix`), the best of 5 runs after a warm-up at the start of the benchmark and 5 at its end; "
        "and the plant alone (same scenario, its disturbances, "
        "hover command, the same 4-step calls per tick).",
        "",
        "| what | wall (s) | plant steps/s | real-time factor |",
        "|---|---|---|---|",
        f"| runner, closed loop | {core['runner_s']:.3f} | {core['runner_steps_per_s']:,.0f} | {core['runner_rtf']:.0f}x |",
        f"| plant alone | {core['plant_s']:.3f} | {core['plant_steps_per_s']:,.0f} | {core['plant_rtf']:.0f}x |",
        "",
        f"(max x error of that run: {core['pos_max_x']:.4f} m, as in the results.)",
        "",
        "## b, c. Node graph in lockstep, against the floor",
        "",
        "The 10 s helix through sim, trajectory, position and attitude nodes, lockstep. Step rate counts the ticks after the first "
        "one is answered (start-up and discovery excluded); latency is per tick, from the odometry leaving the sim to the motor "
        "command for that tick arriving back at it. The floor (`hexrotor_control/floor.py`) sends the same topics, types and "
        f"messages per tick ({rows[0]['messages_per_step']:.2f} published per tick; checked equal to the graph's in each run, "
        f"but for the re-sends of tick 0 until every node is up and the answers replayed to them: "
        f"{'yes' if all(r['same_messages'] for r in rows) else '**no**'}, largest difference "
        f"{max(r['count_diff'] for r in rows):.0f} messages on a topic) with no work in the callbacks, in the same layout, "
        f"alternating with the graph, {len(rows[0]['pair_shares'])} times. Steps/s and latency are each side's fastest run; graph / floor "
        "is the median of the back-to-back pairs' ratios (their range in brackets): this shared VM has fast and slow spells, and the "
        "fastest run of each side can come from different ones.",
        "",
        "| layout | graph steps/s | graph real time | graph latency p50 / p99 / max (us) | floor steps/s | floor latency p50 / p99 / max (us) "
        "| graph / floor |",
        "|---|---|---|---|---|---|---|",
    ]
    names = {"events": "one process, EventsExecutor", "single": "one process, SingleThreadedExecutor", "multi": "one process per node"}
    for r in rows:
        g, f = r["graph"], r["floor"]
        lines.append(
            f"| {names[r['layout']]} | {g['steps_per_s']:.0f} | {g['rtf']:.2f}x | {g['p50_us']:.0f} / {g['p99_us']:.0f} / {g['max_us']:.0f} "
            f"| {f['steps_per_s']:.0f} | {f['p50_us']:.0f} / {f['p99_us']:.0f} / {f['max_us']:.0f} "
            f"| {r['share']:.0%} ({r['pair_shares'][0]:.0%}-{r['pair_shares'][-1]:.0%}) |"
        )
    lines += [
        "",
        f"## d. Wall clock ({wall['duration']:.0f} s)",
        "",
        f"`hexrotor-bringup --real-time` layout (one process per node; the sim and the attitude node on a CPU of their own, the others on "
        f"the rest, as `GraphSpec.cpus` places them), the helix made {wall['duration']:.0f} s long, twice: as the bringup runs it, with "
        "the chain's CPU kept out of idle (`GraphSpec.awake_cpus`), and with `--no-keep-cpu-awake`. The loops run "
        "on the odometry ticks; jitter is |wall time between consecutive ticks - period|. A missed step is a tick a loop skipped, "
        "or one the sim integrated before its own motor command had arrived (it then holds the previous one). A command that misses "
        "the timer firing is waited for up to `command_grace` (half a period): the tick's odometry then goes out when it comes, and "
        "that lateness is in the attitude loop's jitter.",
        "",
        "| run | loop | ticks | jitter p50 / p99 / max (us) | missed |",
        "|---|---|---|---|---|",
    ]
    runs = [("CPU kept awake (default)", wall)] + ([("`--no-keep-cpu-awake`", idle)] if idle else [])
    for run, w in runs:
        for name, label in (("attitude_node", "attitude, 250 Hz"), ("position_node", "position, 50 Hz")):
            if name in w:
                j = w[name]["jitter"]
                lines.append(f"| {run} | {label} | {j['n'] + 1} | {j['p50_us']:.0f} / {j['p99_us']:.0f} / {j['max_us']:.0f} | {w[name]['missed']} |")
    for run, w in runs:
        lines += ["", f"At the sim, {run}: " + _sim_line(w)]
    lines += [
        "",
        "## e. Scaling",
        "",
        "| scenario length (s) | runner wall (s) | runner wall per simulated s (ms) |",
        "|---|---|---|",
    ]
    for r in sc["runner"]:
        lines.append(f"| {r['duration']:.0f} | {r['wall_s']:.2f} | {r['us_per_sim_s'] / 1000:.2f} |")
    per = [r["us_per_sim_s"] for r in sc["runner"]]
    growth_t = per[-1] / per[0] - 1
    verdict = "linear (no growth)" if growth_t <= 0.25 else "**not** linear: the longest run costs more per simulated second"
    lines += [
        "",
        f"Best of 3 per length, the lengths interleaved. Per simulated second the {sc['runner'][-1]['duration']:.0f} s run costs {growth_t:+.0%} against "
        f"the {sc['runner'][0]['duration']:.0f} s one: {verdict}. (Runs on this shared virtual machine vary by about 30 % from one to "
        "the next, which is the spread between the rows.)",
        "",
        "Node graph (in one process, EventsExecutor, no recorder, no monitor), each length in a fresh process:",
        "",
        "| scenario length (s) | RSS before (MB) | RSS after (MB) | wall (s) | real time |",
        "|---|---|---|---|---|",
    ]
    for r in mem:
        lines.append(f"| {r['duration']:.0f} | {r['rss_before_mb']:.1f} | {r['rss_after_mb']:.1f} | {r['wall_s']:.1f} | {r['steady']['rtf']:.2f}x |")
    if "batch" in m:
        bt = m["batch"]
        lines += [
            "",
            "## f. Campaigns: batched against one at a time",
            "",
            f"The shipped campaign `helix_uncertainty` (docs/campaigns.md), TA-SMRC + GA-STSMC, {bt['duration']:.0f} s per sample, "
            f"one process. One at a time: `simulate` on {bt['single_samples']} samples; batched: `simulate_batch` on all {bt['samples']} "
            f"in batches of {bt['batch_size']}. The two alternate batch by batch ({bt['single_samples'] // len(bt['ratio_per_batch'])} "
            f"samples of a batch one at a time, then the batch), best of {bt['passes']} passes each; the batches' own ratios were "
            f"{min(bt['ratio_per_batch']):.1f}x to {max(bt['ratio_per_batch']):.1f}x. Building a sample's scenario (validating it, "
            f"compiling its expressions) costs {bt['build_ms']:.0f} ms either way and is not in these figures.",
            "",
            "| runner | vehicle-seconds per wall second |",
            "|---|---|",
            f"| one at a time | {bt['single_vs']:.0f} |",
            f"| batched | {bt['batched_vs']:.0f} ({bt['ratio']:.1f}x) |",
        ]
    lines += ["", m.get("notes", "").strip(), ""]
    return "\n".join(lines)


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def bench_foxglove(domain: int, folder: Path, duration: float = 5.0, repeats: int = 3) -> dict:
    """The lockstep graph (one process per node) with a live Foxglove viewer against without, in turns: the ratio.

    Each pair of runs flies the same ``duration`` s helix; with ``--foxglove`` a
    :class:`~hexrotor_control.foxglove_client.FoxgloveClient` subscribes to every channel, as
    a user watching. The figure is the sim's flight time (tick 0 to the last tick, start-up
    left out), best of ``repeats`` each; ``ratio`` = with / without (the issue's bound: 1.10).
    """
    import threading

    from hexrotor_control.bringup import GraphSpec, run_multiprocess
    from hexrotor_control.foxglove_client import FoxgloveClient

    path = scenario_file(folder, duration)
    times: dict[str, list[float]] = {"without": [], "with": []}
    received: list[int] = []
    for _ in range(repeats):
        for kind in ("without", "with"):
            port = _free_port() if kind == "with" else None
            spec = GraphSpec(path, foxglove=port)
            stop = threading.Event()
            counts: list[int] = []

            def viewer(port: int = port, stop: threading.Event = stop, counts: list[int] = counts) -> None:
                end = time.monotonic() + 600
                while not stop.is_set() and time.monotonic() < end:
                    try:
                        client = FoxgloveClient(f"ws://127.0.0.1:{port}", keep_payloads=False, open_timeout=2)
                    except OSError:
                        time.sleep(0.2)  # the node is not serving yet
                        continue
                    while not stop.is_set() and not client.closed:
                        client.watch_all(time.monotonic() + 0.5)
                    counts.append(len(client.messages))
                    client.close()
                    return

            thread = threading.Thread(target=viewer, daemon=True) if port else None
            if thread:
                thread.start()
            code, result, stats = run_multiprocess(spec, domain, timeout=1800)  # one run at a time: one domain
            stop.set()
            if thread:
                thread.join(timeout=10)
                received += counts
            if code != 0 or result is None or not result.ok:
                raise RuntimeError(f"foxglove benchmark: the {kind} run failed ({code}, {result.status if result else 'no result'})")
            times[kind].append(float(_sim_timing(stats)["wall_s"]))
    best = {k: min(v) for k, v in times.items()}
    ratio = best["with"] / best["without"]
    return {"duration": duration, "without_s": best["without"], "with_s": best["with"], "ratio": ratio, "runs": times, "viewer_messages": received}


def main(argv: list[str] | None = None) -> int:
    """Entry point ``hexrotor-bench``."""
    ap = argparse.ArgumentParser(prog="hexrotor-bench", description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", help="write the report here (docs/performance.md)")
    ap.add_argument("--json", help="write the raw measurements here")
    ap.add_argument("--domain-id", type=int, default=150, help="first ROS domain id to use (each run takes its own)")
    ap.add_argument("--quick", action="store_true", help="short scaling runs (10/60 s) and a 10 s wall-clock run: a smoke test, not the report")
    ap.add_argument("--notes", help="markdown file appended to the report (what changed and why)")
    ap.add_argument("--memory-probe", type=float, help=argparse.SUPPRESS)
    ap.add_argument(
        "--foxglove", action="store_true", help="only: the lockstep graph with a live Foxglove viewer against without (bench_foxglove), the ratio"
    )
    a = ap.parse_args(argv)
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    if a.foxglove:
        with tempfile.TemporaryDirectory() as tmp:
            fx = bench_foxglove(a.domain_id, Path(tmp), 5.0 if a.quick else 10.0)
        print(json.dumps(fx, indent=1))
        print(f"lockstep flight with a live Foxglove viewer / without: {fx['with_s']:.2f} s / {fx['without_s']:.2f} s = {fx['ratio']:.3f}")
        return 0
    if a.memory_probe:
        print(json.dumps(memory_probe(a.memory_probe, a.domain_id)))
        return 0
    t0 = time.monotonic()
    m: dict = {"machine": machine(), "date": time.strftime("%Y-%m-%d")}
    try:
        print("a. core", flush=True)
        m["core"] = bench_core()
        print(f"  runner {m['core']['runner_rtf']:.0f}x real time, plant alone {m['core']['plant_rtf']:.0f}x", flush=True)
        with tempfile.TemporaryDirectory() as tmp:
            print("b, c. lockstep graph and floor", flush=True)
            m["lockstep"] = bench_lockstep(a.domain_id, Path(tmp))
            print("d. wall clock", flush=True)
            m["wall_idle"] = bench_wall_clock(a.domain_id + 11, Path(tmp), 10.0 if a.quick else 30.0, keep_awake=False)
            m["wall"] = bench_wall_clock(a.domain_id + 10, Path(tmp), 10.0 if a.quick else 30.0)
        print("f. campaigns", flush=True)
        m["batch"] = bench_batch(200 if a.quick else 1000)
        print(f"  batched {m['batch']['batched_vs']:.0f} vehicle-s/s, one at a time {m['batch']['single_vs']:.0f} ({m['batch']['ratio']:.1f}x)", flush=True)
        print("e. scaling", flush=True)
        m["scaling"] = bench_scaling(a.domain_id + 20, (10.0, 60.0) if a.quick else (10.0, 60.0, 600.0), (10.0, 60.0) if a.quick else (60.0, 600.0))
    except (RuntimeError, ScenarioError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    # the core once more at the end: on a shared machine a slow spell at the start would otherwise decide section a
    late = bench_core()
    for key in ("runner", "plant"):
        if late[f"{key}_s"] < m["core"][f"{key}_s"]:
            for k in [k for k in late if k.startswith(key)]:
                m["core"][k] = late[k]
    m["bench_s"] = time.monotonic() - t0
    if a.notes:
        m["notes"] = Path(a.notes).read_text(encoding="utf-8")
    text = report(m)
    print(text)
    if a.json:
        Path(a.json).write_text(json.dumps(m, indent=1), encoding="utf-8")
    if a.out:
        Path(a.out).parent.mkdir(parents=True, exist_ok=True)
        Path(a.out).write_text(text, encoding="utf-8")
        print(f"written: {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
