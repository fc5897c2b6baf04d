"""The benchmarks of the node graph: b. lockstep, c. the floor, d. wall clock, e. scaling."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from hexrotor_control.graph.process import freeze_heap
from hexrotor_control.laws.loops import LoopConfig
from hexrotor_control.tools.bench.measuring import START_UP_MESSAGES, best_of, rss_mb, scenario_file
from hexrotor_sim.scenarios.schema import load

#: The largest ROS domain id Fast DDS takes: its ports are 7400 + 250 x domain + a few, past 65535 above 232.
#: A participant in a higher domain prints "Calculated port number is too high" on its *stdout* and
#: calls exit(1); with the children's stdout discarded and Fast DDS's own log not yet flushed, that
#: was a bare "sim process exited with code 1" (``--domain-id 210``: the lockstep section reaches 239).
MAX_DOMAIN_ID = 232
#: Lockstep repeats (graph and floor alternate, a domain each)
LOCKSTEP_REPEATS = 5
#: Domain ids the benchmark takes from its first one on: the lockstep section's 2 x 3 layouts x repeats, the main job's (+30), admission's (+40, 2 x 3)
DOMAIN_SPAN = 2 * 3 * LOCKSTEP_REPEATS + 16


def check_domains(first: int, span: int = DOMAIN_SPAN) -> str | None:
    """Why ``first`` .. ``first + span - 1`` are not all valid domain ids (None when they are)."""
    if first < 0 or first + span - 1 > MAX_DOMAIN_ID:
        last = MAX_DOMAIN_ID - span + 1
        return f"domain ids {first}-{first + span - 1} needed, but Fast DDS takes 0-{MAX_DOMAIN_ID} (its ports pass 65535 above): give --domain-id 0-{last}"
    return None


# --------------------------------------------------------- b, c. node graph
def _graph_spec(scenario: str, lockstep: bool = True, parameters: dict | None = None):  # noqa: ANN202
    from hexrotor_control.tools.bringup.spec import GraphSpec

    return GraphSpec(scenario, "ta_smrc", "ga_stsmc", "bounded", lockstep=lockstep, monitor=False, parameters=dict(parameters or {}))


def graph_in_process(scenario: str, executor: str, domain_id: int, lockstep: bool = True, context=None, parameters: dict | None = None) -> list[dict]:  # noqa: ANN001
    """The four flight nodes in this process on one executor (of ``context``, else a new one), ``parameters`` per node on top; their stats."""
    import rclpy
    from rclpy.context import Context

    from hexrotor_control.tools.bringup.composed import InProcessGraph

    ctx = context
    if ctx is None:
        ctx = Context()
        rclpy.init(context=ctx, domain_id=domain_id)
    graph = InProcessGraph([_graph_spec(scenario, lockstep, parameters)], ctx, executor, monitor=False)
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
    """Start one process per command (``nice``, ``cpus``: by name, as the bringup places them); wait for ``sim`` to exit, stop the rest; their stats files.

    Each child's stdout and stderr go to a file of its own (a pipe nobody reads can fill and
    stall a chatty child); when the sim fails, the error names the exit and both tails of every
    child that said something (Fast DDS reports some fatal errors on stdout only).
    """
    from hexrotor_control.tools.bringup.processes import start_process, stop

    nice, cpus = nice or {}, cpus or {}
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id))
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    with tempfile.TemporaryDirectory(prefix="hexrotor-bench-") as logs:
        out = {name: open(Path(logs) / f"{name}.log", "w+b") for name in commands}  # noqa: SIM115 - closed below
        try:
            procs = {
                name: start_process(cmd, env, nice.get(name, 0), cpus.get(name), stdout=out[name], stderr=subprocess.STDOUT) for name, cmd in commands.items()
            }
            try:
                rc = procs["sim"].wait(timeout=timeout)
            finally:
                stop(procs)
            if rc != 0:
                from hexrotor_control.tools.bringup.report import describe_exit

                said = []
                for name, f in out.items():
                    f.seek(0)
                    text = f.read().decode(errors="replace").strip()
                    if text:
                        said.append(f"--- {name} (exit {procs[name].returncode}):\n{text[-1500:]}")
                told = "\n" + "\n".join(said) if said else "; no process printed anything"
                raise RuntimeError(f"sim process {describe_exit(rc)} (domain {domain_id}){told}")
        finally:
            for f in out.values():
                f.close()
    return [json.loads(f.read_text(encoding="utf-8")) for f in stats.values() if f.exists()]


def graph_multiprocess(scenario: str, domain_id: int, lockstep: bool = True, timeout: float = 1800.0, keep_awake: bool = True) -> list[dict]:
    """The four flight nodes, one process each (as ``ros2 run`` starts them, placed as the bringup places them); their stats."""
    from hexrotor_control.tools.bringup.processes import awake_command

    spec = _graph_spec(scenario, lockstep)
    spec.keep_awake = keep_awake
    key = {n: "sim" if n == "sim_node" else n for n in spec.nodes()}
    commands = {key[n]: [sys.executable, "-m", f"hexrotor_control.graph.nodes.{n}", *spec.ros_args(n)] for n in spec.nodes()}
    cpus = {key[n]: spec.cpus(n) for n in spec.nodes()}
    awake = spec.awake_cpus()
    if awake:
        commands["awake"], cpus["awake"] = awake_command(), awake
    stats = {n: spec.stats_file(n) for n in spec.nodes()}
    return _processes(commands, domain_id, stats, timeout, {key[n]: spec.niceness(n) for n in spec.nodes()}, cpus)


def floor_multiprocess(ticks: int, domain_id: int, folder: Path, timeout: float = 600.0) -> list[dict]:
    """The floor, one process per role."""
    from hexrotor_control.tools.bench.transport_floor import ROLES

    stats = {r: folder / f"floor_{r}.json" for r in ROLES}
    commands = {r: [sys.executable, "-m", "hexrotor_control.tools.bench.transport_floor", r, "--ticks", str(ticks), "--stats", str(stats[r])] for r in ROLES}
    return _processes(commands, domain_id, stats, timeout)


def floor_in_process(ticks: int, executor: str, domain_id: int) -> list[dict]:
    """The floor's four nodes in this process on one executor."""
    import rclpy
    from rclpy.context import Context

    from hexrotor_control.tools.bench.transport_floor import run_in_process

    freeze_heap()
    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    try:
        return run_in_process(ctx, executor, ticks)
    finally:
        rclpy.shutdown(context=ctx)


def _sim_timing(stats: list[dict]) -> dict:
    from hexrotor_control.tools.bringup.report import sim_timing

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


def bench_lockstep(domain: int, folder: Path, repeats: int = LOCKSTEP_REPEATS) -> list[dict]:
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
    :meth:`~hexrotor_control.tools.bringup.spec.GraphSpec.awake_cpus`), or not (``--no-keep-cpu-awake``).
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


# ----------------------------------------------------------------- e. scaling
def memory_probe(duration: float, domain_id: int) -> dict:
    """In a fresh process: the in-process graph (events) for ``duration`` s; RSS before and after, MB."""
    with tempfile.TemporaryDirectory() as tmp:
        path = scenario_file(Path(tmp), duration)
        import rclpy  # noqa: F401 - import cost is not part of the flight


        before = rss_mb()
        t = time.perf_counter()
        stats = graph_in_process(path, "events", domain_id)
        wall = time.perf_counter() - t
        return {"duration": duration, "rss_before_mb": before, "rss_after_mb": rss_mb(), "wall_s": wall, "steady": step_figures(stats, 250.0)}


def bench_scaling(domain: int, lengths: tuple[float, ...], memory_lengths: tuple[float, ...]) -> dict:
    """Runner wall time per length; graph memory per length (each in its own process)."""
    from hexrotor_control.runner.run import simulate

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
            [sys.executable, "-m", "hexrotor_control.tools.cli.bench", "--memory-probe", str(d), "--domain-id", str(domain + i)],
            capture_output=True,
            text=True,
            check=False,
        )
        if out.returncode != 0:
            raise RuntimeError(f"memory probe ({d} s) failed: {out.stderr[-2000:]}")
        memory.append(json.loads(out.stdout.strip().splitlines()[-1]))
        print(f"  graph  {d:6.0f} s: {memory[-1]['rss_after_mb']:.1f} MB after, {memory[-1]['wall_s']:.1f} s wall", flush=True)
    return {"runner": runner, "memory": memory}


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def bench_foxglove(domain: int, folder: Path, duration: float = 5.0, repeats: int = 3) -> dict:
    """The lockstep graph (one process per node) with a live Foxglove viewer against without, in turns: the ratio.

    Each pair of runs flies the same ``duration`` s helix; with ``--foxglove`` a viewer process
    (``python -m hexrotor_control.tools.bench.foxglove_client``) subscribes to every channel, as a user
    watching (at niceness 19, as foxglove_node runs). The figure is the sim's flight time (tick 0 to the last tick, start-up left out),
    best of ``repeats`` each; ``ratio`` = with / without (the target: at most 1.10).
    """
    from hexrotor_control.tools.bringup.processes import run_multiprocess
    from hexrotor_control.tools.bringup.spec import GraphSpec

    path = scenario_file(folder, duration)
    times: dict[str, list[float]] = {"without": [], "with": []}
    received: list[int] = []
    for _ in range(repeats):
        for kind in ("without", "with"):
            port = _free_port() if kind == "with" else None
            viewer = None
            if port:
                cmd = [sys.executable, "-m", "hexrotor_control.tools.bench.foxglove_client", f"ws://127.0.0.1:{port}"]
                viewer = subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True, preexec_fn=lambda: os.nice(19))  # a viewer yields, as foxglove_node does
            try:
                code, result, stats = run_multiprocess(GraphSpec(path, foxglove=port), domain, timeout=1800)  # one run at a time: one domain
            finally:
                if viewer is not None:
                    try:
                        out, _ = viewer.communicate(timeout=30)  # the server stopped with the graph: the viewer reports and exits
                        received.append(json.loads(out.strip().splitlines()[-1])["messages"])
                    except (subprocess.TimeoutExpired, ValueError, IndexError):
                        viewer.kill()
                        viewer.wait()
            if code != 0 or result is None or not result.ok:
                raise RuntimeError(f"foxglove benchmark: the {kind} run failed ({code}, {result.status if result else 'no result'})")
            times[kind].append(float(_sim_timing(stats)["wall_s"]))
    best = {k: min(v) for k, v in times.items()}
    ratio = best["with"] / best["without"]
    return {"duration": duration, "without_s": best["without"], "with_s": best["with"], "ratio": ratio, "runs": times, "viewer_messages": received}
