"""hexrotor-bringup: start the whole node graph for one scenario, run it to the end, print the metrics.

There is no ``launch`` package off a ROS machine, so this is plain Python::

    hexrotor-bringup --scenario helix --position-controller ta_smrc --attitude-controller ga_stsmc

* each node in its own process by default (``python -m hexrotor_control.nodes.<node>``,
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
import ctypes
import json
import math
import os
import shlex
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import rclpy
import yaml
from rclpy.context import Context

from hexrotor_control.bag import BagError, check_output
from hexrotor_control.loops import LoopConfig
from hexrotor_control.nodes.common import freeze_heap, make_executor
from hexrotor_control.params import nest, preset_paths  # noqa: F401 (nest re-exported)
from hexrotor_control.provenance import scenario_argument
from hexrotor_sim.run import RunResult, format_table, score_series
from hexrotor_sim.scenario import ScenarioError, load

NODES = ("sim_node", "trajectory_node", "position_node", "attitude_node")
RECORDER = "recorder_node"
FOXGLOVE = "foxglove_node"
FOXGLOVE_PORT = 8765  # Foxglove's default for a WebSocket connection (foxglove_node's ``port``)
#: Niceness of the nodes below the 250 Hz loop's rate, on the wall clock (:meth:`GraphSpec.niceness`).
SLOW_NODE_NICENESS = {"trajectory_node": 10, "position_node": 10, RECORDER: 10, FOXGLOVE: 10}
#: The 250 Hz chain: on the wall clock it gets a CPU of its own (:meth:`GraphSpec.cpus`).
FAST_NODES = ("sim_node", "attitude_node")


@dataclass
class GraphSpec:
    """What to start: scenario, laws, parameter files, namespace, time mode."""

    scenario: str = "helix"
    position_controller: str | None = None
    attitude_controller: str | None = None
    params: str = "bounded"
    namespace: str = ""
    lockstep: bool = True
    publish_clock: bool = True
    record: str | None = None  # output folder of the bag, None = no recording
    bag_name: str = ""
    monitor: bool = True  # the bringup's monitor observes the graph (off for benchmarks)
    pin_cpus: bool = True  # wall clock: the 250 Hz chain on a CPU of its own (see cpus())
    keep_awake: bool = True  # wall clock, pinned: that CPU kept out of idle (see awake_cpus())
    parameters: dict[str, dict[str, object]] = field(default_factory=dict)  # more per-node settings
    command_line: str = ""  # stored in the bag (empty: the recorder's own)
    foxglove: int | None = None  # port of a live Foxglove WebSocket server (foxglove_node; 0: any free port), None = none
    preset: str = ""  # the preset's name for the bag's summary (empty: ``params``)
    _tmp: tempfile.TemporaryDirectory | None = field(default=None, init=False, repr=False)

    @property
    def preset_label(self) -> str:
        """The preset as the bag's summary names it."""
        return self.preset or self.params

    def scenario_param(self) -> str:
        """The nodes' ``scenario`` parameter: a shipped name as is, a file as an absolute path (the nodes may run elsewhere)."""
        return str(Path(self.scenario).resolve()) if Path(self.scenario).suffix else self.scenario

    def control_nodes(self) -> list[str]:
        """Nodes of the control graph (no position node when the position loop is off)."""
        sc = load(self.scenario)
        return [n for n in NODES if not (sc.is_attitude_only and n == "position_node")]

    def nodes(self) -> list[str]:
        """Every node to start: the control graph and, when recording, the recorder."""
        return self.control_nodes() + ([RECORDER] if self.record else []) + ([FOXGLOVE] if self.foxglove is not None else [])

    @property
    def observers(self) -> int:
        """Observers the sim waits for: the monitor, and the recorder when recording."""
        return int(self.monitor) + bool(self.record)

    def niceness(self, node: str) -> int:
        """Scheduling niceness of a node's process: rate-monotonic on the wall clock, 0 in lockstep.

        On the wall clock the 250 Hz loop (sim and attitude node) has a 4 ms deadline and the
        50 Hz nodes 20 ms; on a machine with fewer cores than nodes, the slower nodes yield to
        it (an unprivileged process can only lower its own priority). Lockstep has no deadlines.
        """
        return 0 if self.lockstep else SLOW_NODE_NICENESS.get(node, 0)

    def cpus(self, node: str) -> set[int] | None:
        """CPUs a node's process may run on (None: wherever the scheduler puts it).

        On the wall clock, with two CPUs or more, the 250 Hz chain (sim and attitude node) runs
        on the first CPU this process may use and every other node (and the bringup's
        monitor) on the rest, so the 50 Hz nodes' bursts on the position grid never stand
        between a tick's odometry and its rotor command. On the 2-core benchmark machine this
        halved the attitude loop's jitter p99 (docs/performance.md). Lockstep, a single CPU
        and ``pin_cpus=False`` (``--no-pin-cpus``: several graphs on one machine) leave it to
        the scheduler.
        """
        if self.lockstep or not self.pin_cpus:
            return None
        avail = sorted(os.sched_getaffinity(0))
        if len(avail) < 2:
            return None
        return {avail[0]} if node in FAST_NODES else set(avail[1:])

    def awake_cpus(self) -> set[int] | None:
        """The CPU a ``SCHED_IDLE`` busy loop keeps out of idle while the graph runs (:mod:`hexrotor_control.awake`), None for none.

        On the wall clock with the 250 Hz chain pinned (:meth:`cpus`) and ``keep_awake``
        (``--no-keep-cpu-awake`` turns it off): the chain's CPU. On this benchmark machine, a
        virtual machine, a halted vCPU took up to a millisecond or more to wake for its timer
        when the host was busy. The loop keeps the CPU busy, so the attitude loop's jitter
        p99 went from 1.1-1.3 ms to 0.33-0.5 ms in those spells (docs/performance.md). It
        costs one CPU's worth of CPU time for as long as the graph runs.
        """
        return self.cpus("sim_node") if self.keep_awake else None

    def stats_file(self, node: str) -> Path:
        """Where a node writes its publication counts at shutdown."""
        return self._dir() / f"{node}.stats.json"

    def _dir(self) -> Path:
        if self._tmp is None:
            self._tmp = tempfile.TemporaryDirectory(prefix="hexrotor-bringup-")
        return Path(self._tmp.name)

    def overrides(self, node: str) -> dict[str, object]:
        """Parameters the bringup sets for one node on top of the preset's files."""
        if node == FOXGLOVE:  # a viewer, not an observer: the graph never waits for it
            return {"port": int(self.foxglove or 0), **self.parameters.get(node, {})}
        sets: dict[str, object] = {"stats_file": str(self.stats_file(node)), "observers": self.observers}
        if node == RECORDER:
            from .nodes.monitor import expected_topics

            sets.update(use_sim_time=True, output_dir=str(Path(self.record).resolve()), bag_name=self.bag_name, observers=0)
            sc = load(self.scenario)
            sets["expect_topics"] = ",".join(expected_topics(sc.is_attitude_only))
            cfg = LoopConfig.from_file(self.params, self.position_controller, self.attitude_controller)
            pc = "-" if sc.is_attitude_only else cfg.position["controller"]
            info = {"scenario": sc.name, "position_controller": pc, "attitude_controller": cfg.attitude["controller"], "params": self.preset_label}
            sets["run_info"] = ",".join(f"{k}={v}" for k, v in info.items())
            sets["scenario"] = self.scenario_param()
            sets["command_line"] = self.command_line
            return {**sets, **self.parameters.get(node, {})}
        sets["lockstep"] = self.lockstep
        if node in ("sim_node", "trajectory_node", "position_node", "attitude_node"):
            sets["scenario"] = self.scenario_param()
        if node == "sim_node":
            sets["publish_clock"] = self.publish_clock
            # every other node subscribes to odometry; observers (monitor, recorder) announce
            # themselves on recorder/ready once their own subscriptions have matched
            sets["min_subscribers"] = len(self.control_nodes()) - 1
        else:
            sets["use_sim_time"] = True
        if node == "position_node" and self.position_controller:
            sets["controller"] = self.position_controller
        if node == "attitude_node" and self.attitude_controller:
            sets["controller"] = self.attitude_controller
        sets.update(self.parameters.get(node, {}))
        return sets

    def ros_args(self, node: str) -> list[str]:
        """``--ros-args ...`` for one node: namespace, the preset's files, then the overrides file.

        Overrides go in a generated parameter file keyed ``/**/<node>`` and passed last: in
        rclpy a node-specific entry of a file beats a global ``-p name:=value``, so ``-p``
        would silently lose against the preset (e.g. ``controller``).
        """
        args = namespace_args(self.namespace) or ["--ros-args"]
        for f in preset_paths(self.params):
            args += ["--params-file", str(f)]
        args += ["--params-file", str(self._overrides_file(node))]
        return args

    def _overrides_file(self, node: str) -> Path:
        path = self._dir() / f"{node}.yaml"
        path.write_text(yaml.safe_dump({f"/**/{node}": {"ros__parameters": nest(self.overrides(node))}}), encoding="utf-8")
        return path


def namespace_args(namespace: str) -> list[str]:
    """``--ros-args -r __ns:=/<namespace>`` (nothing for the root namespace)."""
    return ["--ros-args", "-r", f"__ns:=/{namespace.strip('/')}"] if namespace.strip("/") else []


def _pdeathsig() -> None:  # runs in the child before exec
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except OSError:
        pass


def start_process(cmd: list[str], env: dict[str, str], nice: int = 0, cpus: set[int] | None = None, **kwargs) -> subprocess.Popen:  # noqa: ANN003
    """Start a node process that dies with this one, at niceness ``nice``, on ``cpus`` (None: any)."""

    def pre() -> None:
        _pdeathsig()
        if nice:
            os.nice(nice)
        if cpus:
            os.sched_setaffinity(0, cpus)

    return subprocess.Popen(cmd, env=env, preexec_fn=pre, **kwargs)


def awake_command() -> list[str]:
    """The command of the busy loop that keeps the chain's CPU out of idle (:meth:`GraphSpec.awake_cpus`)."""
    return [sys.executable, "-m", "hexrotor_control.awake"]


def node_class(name: str):  # noqa: ANN201
    """The node class of a node module (for in-process graphs)."""
    from .nodes import attitude_node, position_node, recorder_node, sim_node, trajectory_node

    if name == FOXGLOVE:
        from .nodes.foxglove_node import FoxgloveNode

        return FoxgloveNode
    return {
        RECORDER: recorder_node.RecorderNode,
        "sim_node": sim_node.SimNode,
        "trajectory_node": trajectory_node.TrajectoryNode,
        "position_node": position_node.PositionNode,
        "attitude_node": attitude_node.AttitudeNode,
    }[name]


def drain(executor, monitors: list, expected: list[int | None], idle: float = 3.0, cap: float = 120.0) -> None:  # noqa: ANN001
    """Spin until every monitor holds its expected ticks, or nothing new arrived for ``idle`` s.

    Lockstep topics are KEEP_ALL: a monitor that falls behind slows the graph instead of
    losing messages, so after the sim stops there can be a backlog. Its size depends on the
    machine's load, so the wait is on progress, not on a fixed time (``cap`` bounds it).
    """
    end = time.monotonic() + cap
    last = [-1] * len(monitors)
    last_change = time.monotonic()
    while time.monotonic() < end:
        counts = [m.ticks() for m in monitors]
        if all(e is not None and c >= e for c, e in zip(counts, expected)):
            break
        if counts != last:
            last, last_change = counts, time.monotonic()
        elif time.monotonic() - last_change > idle:
            break
        executor.spin_once(timeout_sec=0.05)


class InProcessGraph:
    """Every node of one or more vehicles in this process, on one executor (tests, --single-process)."""

    def __init__(self, specs: list[GraphSpec], context: Context, executor: str = "events", monitor: bool = True) -> None:
        from .nodes.monitor import Monitor, expected_topics

        self.context = context
        self.executor = make_executor(executor, context)
        self.nodes = []
        self.sims = []
        self.monitors = []
        for spec in specs:
            for name in spec.nodes():
                if name == "sim_node":
                    spec.parameters.setdefault(name, {})["exit_at_end"] = False  # this process keeps running
                node = node_class(name)(context=context, cli_args=spec.ros_args(name))
                self.nodes.append(node)
                if name == "sim_node":
                    self.sims.append(node)
            if monitor:
                ns = namespace_args(spec.namespace)
                mon = Monitor(expected_topics(load(spec.scenario).is_attitude_only), context=context, cli_args=ns)
                self.monitors.append(mon)
                self.nodes.append(mon)
        for n in self.nodes:
            self.executor.add_node(n)
        freeze_heap()  # as a node process does once its node is built: no full collection walks the start-up heap mid-flight

    def spin_until_done(self, timeout: float = 600.0) -> bool:
        """Spin until every sim finished its scenario; False on timeout."""
        end = time.monotonic() + timeout
        while not all(s.finished for s in self.sims):
            if time.monotonic() > end:
                return False
            self.executor.spin_once(timeout_sec=0.1)
        drain(self.executor, self.monitors, [s.vehicle.tick for s in self.sims], idle=1.0)
        return True

    def stats(self) -> list[dict]:
        """Per-node publication (and recording) counts so far."""
        return [n.stats() for n in self.nodes if hasattr(n, "stats")]

    def close(self) -> None:
        """Destroy every node and the executor."""
        self.executor.shutdown()
        for n in self.nodes:
            n.destroy_node()


def traffic(stats: list[dict]) -> tuple[str, bool, str | None]:
    """Published vs recorded per topic as a markdown table; True when they are all equal.

    Returns the table, the verdict and the bag path (None when nothing was recorded).
    ``/tf`` is derived by the recorder from odometry and is listed apart.
    """
    published: dict[str, int] = {}
    recorded: dict[str, int] | None = None
    bag = None
    for st in stats:
        for topic, n in st.get("published", {}).items():
            published[topic] = published.get(topic, 0) + n
        if "recorded" in st:
            recorded, bag = st["recorded"], st.get("bag")
    if recorded is None:
        return "", True, None
    rows = ["| topic | published | in the bag |", "|---|---|---|"]
    ok = True
    for topic in sorted(set(published) | set(recorded)):
        if topic == "/tf":
            continue
        pub, rec = published.get(topic, 0), recorded.get(topic, 0)
        ok &= pub == rec
        rows.append(f"| {topic} | {pub} | {rec}{'' if pub == rec else '  <- MISMATCH'} |")
    if "/tf" in recorded:
        rows.append(f"| /tf (derived from odometry) | - | {recorded['/tf']} |")
    return "\n".join(rows), ok, bag


def score(monitor, scenario_name: str, spec: GraphSpec) -> RunResult:  # noqa: ANN001
    """Metrics of a monitored run, in the runner's result type."""
    sc = load(scenario_name)
    cfg = LoopConfig.from_file(spec.params, spec.position_controller, spec.attitude_controller)
    series = monitor.series()
    res = RunResult(sc.name, cfg.position["controller"] if not sc.is_attitude_only else "-", cfg.attitude["controller"], "ok", series)
    res.metrics = score_series(series, sc)
    return res


def _cpu_list(cpus: set[int]) -> str:
    return ",".join(map(str, sorted(cpus)))


def describe_exit(code: int) -> str:
    """``exited with code 1`` / ``was killed by SIGKILL``."""
    if code < 0:
        try:
            return f"was killed by {signal.Signals(-code).name}"
        except ValueError:
            return f"was killed by signal {-code}"
    return f"exited with code {code}"


def run_multiprocess(spec: GraphSpec, domain_id: int, timeout: float, failsafe_grace: float = 3.0) -> tuple[int, RunResult | None, list[dict]]:
    """Start each node as a process, monitor from here, stop everything at the end.

    When a node dies mid-flight the others keep running for ``failsafe_grace`` seconds of
    wall time, so their failsafes engage and are recorded; then the graph is stopped (the
    recorder closes its bag) and the exit code is 1.
    """
    from .nodes.monitor import Monitor, expected_topics

    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id))
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    ns = namespace_args(spec.namespace)
    mon = Monitor(expected_topics(load(spec.scenario).is_attitude_only), context=ctx, cli_args=ns)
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
            cmd = [sys.executable, "-m", f"hexrotor_control.nodes.{name}", *spec.ros_args(name)]
            procs[name] = start_process(cmd, env, spec.niceness(name), place[name])
            where = f", CPU {_cpu_list(place[name])}" if place[name] else ""
            print(f"started {name} (pid {procs[name].pid}{where})", file=sys.stderr, flush=True)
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
        expected = load(spec.scenario).duration * LoopConfig.from_file(spec.params).attitude_rate
        if code == 0:
            drain(ex, [mon], [round(expected) if spec.lockstep else None])
    except KeyboardInterrupt:
        print("interrupted: stopping the graph", file=sys.stderr)
        code = 130
    finally:
        stop({**procs, **helpers})
        os.sched_setaffinity(0, own_cpus)
    stats = []
    for name in spec.nodes():
        f = spec.stats_file(name)
        if f.exists():
            stats.append(json.loads(f.read_text(encoding="utf-8")))
    result = score(mon, spec.scenario, spec) if code == 0 else None
    if result is not None:
        if spec.lockstep:  # every tick is answered in lockstep; anything less is a fault
            result.status = "ok" if mon.ticks() == round(expected) else f"incomplete: {mon.ticks()} of {round(expected)} ticks"
        else:  # wall clock: time does not wait, a timer can skip a tick when /clock jumps
            print(wall_clock_summary(mon, round(expected), sim_timing(stats)), file=sys.stderr)
    ex.shutdown()
    mon.destroy_node()
    rclpy.shutdown(context=ctx)
    return code, result, stats


def sim_timing(stats: list[dict]) -> dict:
    """The sim's timing (:meth:`SimNode.timing`: latency, late commands, wall time) among nodes' stats; {} when none has it."""
    return next((st["timing"] for st in stats if "latency" in st.get("timing", {})), {})


def wall_clock_summary(monitor, expected: int, sim_timing: dict) -> str:  # noqa: ANN001
    """``wall clock: the attitude loop answered N of M ticks``, and when some are missing, where they went.

    A tick is missing from the monitor's series either because the loop did not answer it in
    time (the sim counts those, ``late_commands``) or because the monitor did not hear it;
    the first and last rotor-command stamps heard, and the gaps between, tell which.
    """
    ticks = monitor.ticks()
    line = f"wall clock: the attitude loop answered {ticks} of {expected} ticks"
    if ticks >= expected:
        return line
    heard = sorted(monitor.by_stamp.get("command/motor_speed", {}))
    late = sim_timing.get("late_commands")
    why = [f"the sim held the last command for {late} late ones" if late is not None else "no timing from the sim"]
    if heard:
        steps = np.diff(heard)
        gaps = int(np.count_nonzero(steps > 1.5 * steps.min())) if len(steps) else 0
        span = f"{heard[0] / 1e9:.3f}-{heard[-1] / 1e9:.3f} s"
        why.append(f"the monitor heard {len(heard)} rotor commands stamped {span} with {gaps} gap{'' if gaps == 1 else 's'}")
    else:
        why.append("the monitor heard no rotor command")
    return f"{line} ({'; '.join(why)})"


def stop(procs: dict[str, subprocess.Popen], grace: float = 5.0) -> None:
    """SIGINT every live child, then SIGKILL what is still alive after ``grace`` seconds."""
    for p in procs.values():
        if p.poll() is None:
            p.send_signal(signal.SIGINT)
    end = time.monotonic() + grace
    for p in procs.values():
        try:
            p.wait(timeout=max(0.0, end - time.monotonic()))
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()


def run_single_process(spec: GraphSpec, domain_id: int, executor: str, timeout: float) -> tuple[int, RunResult | None, list[dict]]:
    """All nodes in this process on one executor."""
    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    graph = InProcessGraph([spec], ctx, executor)  # its monitor announces itself ready
    stats: list[dict] = []
    try:
        ok = graph.spin_until_done(timeout)
        result = score(graph.monitors[0], spec.scenario, spec)
        failure = graph.sims[0].failure
        if failure:
            result.status = failure
        code = 0 if ok and not failure else 1
    except KeyboardInterrupt:
        code, result = 130, None
    finally:
        stats = graph.stats()
        graph.close()
        rclpy.shutdown(context=ctx)
    return code, result, stats


def main(argv: list[str] | None = None) -> int:
    """Entry point ``hexrotor-bringup``."""
    ap = argparse.ArgumentParser(prog="hexrotor-bringup", description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default="helix", help="shipped scenario name, path to a scenario YAML, or a bag (its scenario and parameters flown again)")
    ap.add_argument("--position-controller", choices=("ta_smrc", "smc", "pid"))
    ap.add_argument("--attitude-controller", choices=("ga_stsmc", "smc", "pid"))
    ap.add_argument("--params", help="parameter preset (bounded, paper) or a ROS params YAML path (default: bounded, or a --scenario bag's own)")
    ap.add_argument("--namespace", default="", help="namespace of every node and topic, e.g. uav1")
    ap.add_argument("--single-process", action="store_true", help="all nodes in this process, one executor")
    ap.add_argument("--executor", choices=("events", "single"), default="events", help="executor for --single-process")
    ap.add_argument("--real-time", action="store_true", help="1x wall clock instead of lockstep")
    ap.add_argument(
        "--no-pin-cpus", action="store_true", help="--real-time: leave every process to the scheduler (default: the 250 Hz chain on a CPU of its own)"
    )
    ap.add_argument(
        "--no-keep-cpu-awake",
        action="store_true",
        help="--real-time: let the 250 Hz chain's CPU idle between ticks (default: a SCHED_IDLE busy loop keeps it awake; see hexrotor_control.awake)",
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
    a = ap.parse_args(argv)
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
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
        pc = "-" if load(a.scenario).is_attitude_only else cfg.position["controller"]
        spec.bag_name = a.bag_name or f"{Path(a.scenario).stem}_{pc}_{cfg.attitude['controller']}_{time.strftime('%Y%m%d_%H%M%S')}".replace("-_", "")
    t0 = time.monotonic()
    if a.single_process:
        code, result, stats = run_single_process(spec, a.domain_id, a.executor, a.timeout)
    else:
        code, result, stats = run_multiprocess(spec, a.domain_id, a.timeout, a.failsafe_grace)
    wall = time.monotonic() - t0
    if result is not None:
        print(format_table([result]))
        sim_s = result.series["t"][-1] + 1.0 / LoopConfig.from_file(a.params).attitude_rate if len(result.series["t"]) else 0.0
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
        if not a.no_figures and code == 0:
            from .analysis import figures, read_bag, write_tables

            out = Path(a.record) / "figures" / Path(bag).name
            out.mkdir(parents=True, exist_ok=True)
            runs = [read_bag(bag, a.namespace)]  # the plots come from the bag, as a user's own analysis would
            write_tables(runs, out)
            for f in figures(runs, out):
                print(f"figure: {f}")
    return code


if __name__ == "__main__":
    sys.exit(main())
