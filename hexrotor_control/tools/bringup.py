"""hexrotor-bringup: start the whole node graph for one scenario, run it to the end, print the metrics.

There is no ``launch`` package off a ROS machine, so this is plain Python::

    hexrotor-bringup --scenario helix --position-controller ta_smrc --attitude-controller ga_stsmc

* each node in its own process by default (``python -m hexrotor_control.graph.nodes.<node>``,
  the same modules ``ros2 run hexrotor_control <node>`` starts), or all in one process with
  one executor (``--single-process``, ``--executor events|single``);
* lockstep sim time by default, ``--real-time`` for 1x wall clock;
* the scenario runs to its end, then every node is stopped and the bringup exits 0;
  Ctrl-C stops everything; a node that dies makes the bringup stop the others and exit
  non-zero. Children are tied to the bringup (``PR_SET_PDEATHSIG``), so none is orphaned
  even if the bringup itself is killed.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shlex
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from hexrotor_control.tools.bringup_report import Timeline, _mark, describe_exit, sim_timing, traffic, wall_clock_summary

if TYPE_CHECKING:
    from hexrotor_control.runner.run import RunResult
    from hexrotor_control.tools.launch import GraphSpec

# rclpy, numba's kernels and scipy are imported inside the functions: a recording bringup starts its recorder first
FOXGLOVE_PORT = 8765  # Foxglove's default for a WebSocket connection (foxglove_node's ``port``)


def score(monitor, scenario_name: str, spec: GraphSpec) -> RunResult:  # noqa: ANN001
    """Metrics of a monitored run, in the runner's result type."""
    from hexrotor_control.laws.loops import LoopConfig
    from hexrotor_control.runner.run import RunResult, score_series
    from hexrotor_sim.scenarios.schema import load

    sc = spec.loaded_scenario() if scenario_name == spec.scenario else load(scenario_name)
    cfg = LoopConfig.from_file(spec.params, spec.position_controller, spec.attitude_controller)
    series = monitor.series()
    res = RunResult(sc.name, cfg.position["controller"] if not sc.is_attitude_only else "-", cfg.attitude["controller"], "ok", series)
    res.metrics = score_series(series, sc)
    return res


def _cpu_list(cpus: set[int]) -> str:
    return ",".join(map(str, sorted(cpus)))


def run_multiprocess(
    spec: GraphSpec, domain_id: int, timeout: float, failsafe_grace: float = 3.0, timeline: Timeline | None = None
) -> tuple[int, RunResult | None, list[dict]]:
    """Start each node as a process, monitor from here, stop everything at the end.

    When a node dies mid-flight the others keep running for ``failsafe_grace`` seconds of
    wall time, so their failsafes engage and are recorded; then the graph is stopped (the
    recorder closes its bag) and the exit code is 1.
    """
    import rclpy
    from rclpy.context import Context

    from hexrotor_control.graph.nodes.monitor import Monitor, expected_topics
    from hexrotor_control.graph.process import make_executor
    from hexrotor_control.laws.loops import LoopConfig
    from hexrotor_control.tools.launch import RECORDER, RECORDER_STOP_GRACE, awake_command, drain, namespace_args, start_process, stop

    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id))
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    ns = namespace_args(spec.namespace)
    mon = Monitor(expected_topics(spec.loaded_scenario().is_attitude_only), context=ctx, cli_args=ns)
    ex = make_executor("events", ctx)  # the monitor hears every topic: the faster executor
    ex.add_node(mon)
    procs: dict[str, subprocess.Popen] = {}
    helpers: dict[str, subprocess.Popen] = {}
    code = 0
    own_cpus = os.sched_getaffinity(0)
    # placed from this process's CPUs before the monitor moves it (cpus() reads them)
    place = {name: spec.cpus(name) for name in [*spec.nodes(), "monitor"]}
    awake = spec.awake_cpus()
    try:
        if place["monitor"]:  # the monitor hears every topic: it runs with the slower nodes
            os.sched_setaffinity(0, place["monitor"])
        if awake:
            helpers["awake"] = start_process(awake_command(), env, 0, awake)
            print(f"keeping CPU {_cpu_list(awake)} out of idle (pid {helpers['awake'].pid}; --no-keep-cpu-awake)", file=sys.stderr, flush=True)
        for name in spec.nodes():
            cmd = [sys.executable, "-m", f"hexrotor_control.graph.nodes.{name}", *spec.ros_args(name)]
            procs[name] = start_process(cmd, env, spec.niceness(name), place[name])
            where = f", CPU {_cpu_list(place[name])}" if place[name] else ""
            print(f"started {name} (pid {procs[name].pid}{where})", file=sys.stderr, flush=True)
        _mark(timeline, "node processes launched")
        end = time.monotonic() + timeout
        while True:
            ex.spin_once(timeout_sec=0.05)
            sim = procs["sim_node"].poll()
            dead = {n: p.returncode for n, p in procs.items() if n != "sim_node" and p.poll() is not None}
            if dead:
                for n, rc in dead.items():
                    print(f"error: {n} (pid {procs[n].pid}) {describe_exit(rc)} mid-flight", file=sys.stderr)
                print(f"keeping the rest of the graph up for {failsafe_grace:g} s so its failsafes engage and are recorded", file=sys.stderr, flush=True)
                grace_end = time.monotonic() + failsafe_grace
                while time.monotonic() < grace_end and procs["sim_node"].poll() is None:
                    ex.spin_once(timeout_sec=0.05)
                for node, (ns, mode) in sorted(mon.failsafes().items()):
                    print(f"failsafe: {node} entered {mode} at t={ns / 1e9:.3f} s", file=sys.stderr)
                if not mon.failsafes():
                    print("failsafe: no node reported a failsafe", file=sys.stderr)
                print("stopping the graph", file=sys.stderr)
                code = 1
                break
            if sim is not None:
                if sim != 0:
                    print(f"error: sim_node exited with code {sim}" + (" (the vehicle diverged)" if sim == 3 else ""), file=sys.stderr)
                    code = 1
                break
            if time.monotonic() > end:
                print(f"error: scenario did not finish within {timeout} s", file=sys.stderr)
                code = 1
                break
        expected = spec.loaded_scenario().duration * LoopConfig.from_file(spec.params, spec.position_controller, spec.attitude_controller).attitude_rate
        if code == 0:
            drain(ex, [mon], [round(expected) if spec.lockstep else None])
        _mark(timeline, "the monitor's backlog drained")
    except KeyboardInterrupt:
        print("interrupted: stopping the graph", file=sys.stderr)
        code = 130
    finally:
        if RECORDER in procs:  # first, while every writer is up: it takes what is still on its way, then finishes the bag
            stop({RECORDER: procs[RECORDER]}, grace=RECORDER_STOP_GRACE)
        stop({**procs, **helpers})
        os.sched_setaffinity(0, own_cpus)
        _mark(timeline, "graph stopped: node processes exited, bag closed")
    stats = []
    for name in spec.nodes():
        f = spec.stats_file(name)
        if f.exists():
            stats.append(json.loads(f.read_text(encoding="utf-8")))
    result = score(mon, spec.scenario, spec) if code == 0 else None
    _mark(timeline, "series and metrics from the monitor")
    if result is not None:
        if spec.lockstep:  # every tick is answered in lockstep; anything less is a fault
            result.status = "ok" if mon.ticks() == round(expected) else f"incomplete: {mon.ticks()} of {round(expected)} ticks"
        else:  # wall clock: time does not wait, a timer can skip a tick when /clock jumps
            print(wall_clock_summary(mon, round(expected), sim_timing(stats)), file=sys.stderr)
    ex.shutdown()
    mon.destroy_node()
    rclpy.shutdown(context=ctx)
    return code, result, stats


def run_single_process(
    spec: GraphSpec,
    domain_id: int,
    executor: str,
    timeout: float,
    timeline: Timeline | None = None,
    recorder_apart: bool = True,
    standby: subprocess.Popen | None = None,
    reap: list[subprocess.Popen] | None = None,
    started: Callable[[], None] | None = None,
) -> tuple[int, RunResult | None, list[dict]]:
    """All nodes in this process on one executor; with ``recorder_apart`` the recorder in a process of its own.

    The composition of the node graph (a ROS 2 component container): the sim, the trajectory,
    position and attitude nodes and the monitor share one executor, their messages the same
    DDS topics as across processes. The recorder, when recording, runs beside it as
    ``ros2 bag record`` would (``python -m hexrotor_control.graph.nodes.recorder_node``): it
    only copies bytes, on the other CPU, while the container flies (``recorder_apart=False``,
    ``--recorder-in-process``: in the container too). ``standby``: that process, started
    earlier by :func:`standby_recorder` (its imports done), is given its arguments now.
    ``reap``: once the recorder's bag is complete, its process goes in there to be waited for
    later (its interpreter exits while the caller goes on); without it, it is waited for here.
    ``started``: called once the first tick is answered (the figure workers start then).
    """
    import rclpy
    from rclpy.context import Context

    from hexrotor_control.tools.launch import RECORDER, RECORDER_STOP_GRACE, InProcessGraph, start_process, stop, stop_recorder

    recorder = None
    if spec.record and recorder_apart and standby is not None and standby.poll() is None:
        recorder = standby  # first: it starts while this process builds the graph
        recorder.stdin.write(json.dumps(spec.ros_args(RECORDER)) + "\n")
        recorder.stdin.close()
    elif spec.record and recorder_apart:
        env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id))
        env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
        cmd = [sys.executable, "-m", f"hexrotor_control.graph.nodes.{RECORDER}", *spec.ros_args(RECORDER)]
        recorder = start_process(cmd, env, spec.niceness(RECORDER), spec.cpus(RECORDER))
    if recorder is not None:
        print(f"started {RECORDER} (pid {recorder.pid}) beside the graph's process", file=sys.stderr, flush=True)
    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    graph = InProcessGraph([spec], ctx, executor, apart=(RECORDER,) if recorder else ())  # its monitor announces itself ready
    _mark(timeline, "nodes built in this process" + (f" ({RECORDER} beside it)" if recorder else ""))
    stats: list[dict] = []
    try:
        ok = graph.spin_until_done(timeout, alive=(lambda: recorder.poll() is None) if recorder else None, started=started)
        if recorder is not None and recorder.poll() is not None:
            print(f"error: {RECORDER} (pid {recorder.pid}) {describe_exit(recorder.returncode)}", file=sys.stderr)
        _mark(timeline, "the monitor's backlog drained")
        result = score(graph.monitors[0], spec.scenario, spec)
        _mark(timeline, "series and metrics from the monitor")
        failure = graph.sims[0].failure
        if failure:
            result.status = failure
        code = 0 if ok and not failure else 1
    except KeyboardInterrupt:
        code, result = 130, None
    finally:
        stats = graph.stats()
        if recorder is not None:  # first, while the graph's writers are up: it takes what is still on its way, then finishes the bag
            published: dict[str, int] = {}
            for st in stats:
                for topic, n in st.get("published", {}).items():
                    published[topic] = published.get(topic, 0) + n
            if stop_recorder(spec, recorder, published) and reap is not None:
                reap.append(recorder)
            else:
                stop({RECORDER: recorder}, grace=RECORDER_STOP_GRACE)
                if recorder.returncode != 0:
                    code = code or 1
        graph.close()
        rclpy.shutdown(context=ctx)
        if recorder is not None:
            f = spec.stats_file(RECORDER)
            if f.exists():
                stats.append(json.loads(f.read_text(encoding="utf-8")))
        _mark(timeline, "nodes destroyed, bag closed")
    return code, result, stats


def main(argv: list[str] | None = None) -> int:
    """Entry point ``hexrotor-bringup``."""
    ap = argparse.ArgumentParser(prog="hexrotor-bringup", description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default="helix", help="shipped scenario name, path to a scenario YAML, or a bag (its scenario and parameters flown again)")
    ap.add_argument("--position-controller", choices=("ta_smrc", "smc", "pid"))
    ap.add_argument("--attitude-controller", choices=("ga_stsmc", "smc", "pid"))
    ap.add_argument("--params", help="preset (bounded, paper, settling, tuned: the pair's overlay) or a params YAML (default: bounded, or a bag's own)")
    ap.add_argument("--namespace", default="", help="namespace of every node and topic, e.g. uav1")
    ap.add_argument(
        "--single-process",
        action="store_true",
        help="all nodes in this process, one executor (a component container); with --record the recorder runs beside it, in a process of its own",
    )
    ap.add_argument("--recorder-in-process", action="store_true", help="--single-process --record: the recorder in the graph's process too")
    ap.add_argument("--executor", choices=("events", "single"), default="events", help="executor for --single-process")
    ap.add_argument("--real-time", action="store_true", help="1x wall clock instead of lockstep")
    ap.add_argument(
        "--no-pin-cpus", action="store_true", help="--real-time: leave every process to the scheduler (default: the 250 Hz chain on a CPU of its own)"
    )
    ap.add_argument(
        "--no-keep-cpu-awake",
        action="store_true",
        help="--real-time: let the 250 Hz chain's CPU idle between ticks (default: a SCHED_IDLE busy loop keeps it awake; see hexrotor_control.tools.awake)",
    )
    ap.add_argument("--domain-id", type=int, default=int(os.environ.get("ROS_DOMAIN_ID", "0")), help="ROS domain id")
    ap.add_argument("--timeout", type=float, default=600.0, help="give up after this many seconds of wall time")
    ap.add_argument("--no-figures", action="store_true", help="with --record: no figures from the bag")
    ap.add_argument("--failsafe-grace", type=float, default=3.0, help="when a node dies, keep the rest up this long (s) before stopping")
    ap.add_argument("--record", metavar="DIR", help="record a rosbag2 MCAP bag of every topic into DIR")
    ap.add_argument(
        "--foxglove",
        nargs="?",
        type=int,
        const=FOXGLOVE_PORT,
        metavar="PORT",
        help="serve every topic live over the Foxglove WebSocket protocol on PORT (default 8765): open ws://localhost:PORT in Foxglove",
    )
    ap.add_argument("--bag-name", default="", help="name of the bag directory (default: <scenario>_<position>_<attitude>_<time>)")
    ap.add_argument("--timing", action="store_true", help="print where the wall time went, phase by phase, from the command's start to its exit")
    ap.add_argument("--timing-json", metavar="FILE", help="write those phases as JSON to FILE (hexrotor-bench)")
    a = ap.parse_args(argv)
    signal.signal(signal.SIGINT, signal.default_int_handler)  # stopped by SIGINT as ros2 launch is, even if a shell started it with SIGINT ignored
    timeline = Timeline()
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    workers = None
    if a.record and not a.no_figures:
        from hexrotor_control.tools.figure_pool import FigureWorkers

        workers = FigureWorkers(start=not a.single_process)  # they import while the graph flies (one process: from its first tick)
    standby = None
    if a.record and a.single_process and not a.recorder_in_process:
        standby = standby_recorder(a.domain_id)  # it imports while this process does
    try:
        return _bringup(a, argv, timeline, workers, standby)
    finally:
        if workers is not None:
            workers.close()
        if standby is not None and standby.poll() is None and standby.stdin is not None and not standby.stdin.closed:
            standby.kill()  # never given its arguments (the bringup stopped before the graph): nothing recorded
            standby.wait()


def standby_recorder(domain_id: int) -> subprocess.Popen:
    """The recorder's process, started now with ``ARGS_ON_STDIN`` (``graph.process``): it imports while the bringup does, then waits for its arguments."""
    from hexrotor_control.graph.process import ARGS_ON_STDIN
    from hexrotor_control.tools.launch import RECORDER, start_process

    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id))
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    return start_process([sys.executable, "-m", f"hexrotor_control.graph.nodes.{RECORDER}", ARGS_ON_STDIN], env, stdin=subprocess.PIPE, text=True)


def _bringup(a: argparse.Namespace, argv: list[str] | None, timeline: Timeline, workers, standby=None) -> int:  # noqa: ANN001
    from hexrotor_control.graph.bag import BagError, check_output
    from hexrotor_control.graph.provenance import scenario_argument
    from hexrotor_control.laws.loops import LoopConfig
    from hexrotor_control.runner.run import format_table
    from hexrotor_control.tools.launch import GraphSpec
    from hexrotor_sim.scenarios.schema import ScenarioError

    try:
        a.scenario, a.params, preset = scenario_argument(a.scenario, a.params)
    except (BagError, ScenarioError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    spec = GraphSpec(
        a.scenario,
        a.position_controller,
        a.attitude_controller,
        a.params,
        a.namespace,
        lockstep=not a.real_time,
        record=a.record,
        pin_cpus=not a.no_pin_cpus,
        keep_awake=not a.no_keep_cpu_awake,
        command_line=shlex.join(["hexrotor-bringup", *(sys.argv[1:] if argv is None else argv)]),
        preset=preset,
        foxglove=a.foxglove,
    )
    try:
        spec.nodes()
        cfg = LoopConfig.from_file(a.params, a.position_controller, a.attitude_controller)
        if a.record:
            check_output(Path(a.record), 50 * 2**20)
    except (ScenarioError, FileNotFoundError, BagError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if a.record:
        pc = "-" if spec.loaded_scenario().is_attitude_only else cfg.position["controller"]
        spec.bag_name = a.bag_name or f"{Path(a.scenario).stem}_{pc}_{cfg.attitude['controller']}_{time.strftime('%Y%m%d_%H%M%S')}".replace("-_", "")
    timeline.mark("interpreter, imports, arguments, scenario and parameters")
    t0 = time.monotonic()
    reap: list[subprocess.Popen] = []  # the recorder's process, its bag complete, exiting while the figures are drawn
    if a.single_process:
        figures = workers.start if workers is not None else None  # the figure workers start once the first tick is out
        code, result, stats = run_single_process(spec, a.domain_id, a.executor, a.timeout, timeline, not a.recorder_in_process, standby, reap, figures)
    else:
        code, result, stats = run_multiprocess(spec, a.domain_id, a.timeout, a.failsafe_grace, timeline)
    wall = time.monotonic() - t0
    sim_s = 0.0
    if result is not None:
        print(format_table([result]))
        rate = cfg.attitude_rate
        sim_s = result.series["t"][-1] + 1.0 / rate if len(result.series["t"]) else 0.0
        mode = "single process" if a.single_process else "multi-process"
        flight = sim_timing(stats).get("wall_s", math.nan)  # the sim's own: tick 0 out to the last tick
        kind = f"{mode}, {'wall clock' if a.real_time else 'lockstep'}"
        if flight > 0:
            rate = f"{sim_s:.2f} s simulated in {flight:.2f} s of flight ({sim_s / flight:.2f}x real time)"
            print(f"{kind}: {rate}; {wall:.1f} s in all, start-up and shutdown included")
        else:
            print(f"{kind}: {sim_s:.2f} s simulated in {wall:.2f} s wall, start-up and shutdown included ({sim_s / wall:.2f}x real time)")
        if not result.ok:
            print(f"error: {result.status}", file=sys.stderr)
            code = code or 1
    table, same, bag = traffic(stats)
    if bag and code != 0 and not result:
        print(f"\nbag (what was published until the graph stopped): {bag}")
    elif bag:
        print("\nmessages per topic, published and recorded:\n" + table)
        print(f"\nbag: {bag}")
        if not same:
            print("error: the bag does not hold every published message", file=sys.stderr)
            code = code or 1
    timeline.mark("metrics table, messages per topic")
    if bag and workers is not None and code == 0:
        from hexrotor_control.tools.analysis import MAIN_JOB_FIGURES

        out = Path(a.record) / "figures" / Path(bag).name
        # the plots come from the bag, as a user's own analysis would (hexrotor-analyze draws the same PNGs, and more)
        try:
            for f in workers.draw(Path(bag), a.namespace, out, MAIN_JOB_FIGURES):
                print(f"figure: {f}")
        except RuntimeError as exc:
            print(f"error: figures: {exc}", file=sys.stderr)
            code = code or 1
        timeline.mark(f"figures ({len(MAIN_JOB_FIGURES)}, {workers.n} worker processes, from the bag)")
    if reap:
        from hexrotor_control.tools.launch import RECORDER_STOP_GRACE, stop

        stop({str(p.pid): p for p in reap}, grace=RECORDER_STOP_GRACE, signal_first=False)
        for p in (p for p in reap if p.returncode != 0):
            print(f"error: recorder_node (pid {p.pid}) {describe_exit(p.returncode)} after finishing the bag", file=sys.stderr)
            code = code or 1
    if a.timing or a.timing_json:
        text, doc = timeline.report(stats, sim_s)
        if a.timing:
            print("\ntiming (wall, s from the command's start):\n" + text)
        if a.timing_json:
            doc["mode"] = "single process" if a.single_process else "multi-process"
            Path(a.timing_json).write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    return code


if __name__ == "__main__":
    sys.exit(main())
