"""One process per node: starting and stopping node processes, and the multi-process graph (:func:`run_multiprocess`).

Children are tied to this process (``PR_SET_PDEATHSIG``), so none is orphaned even if it is killed.
"""

from __future__ import annotations

import ctypes
import json
import os
import signal
import subprocess
import sys
import time
from typing import TYPE_CHECKING

from hexrotor_control.tools.bringup.launch_entries import MONITOR
from hexrotor_control.tools.bringup.monitoring import drain, score
from hexrotor_control.tools.bringup.report import Timeline, _mark, describe_exit, sim_timing, wall_clock_summary
from hexrotor_control.tools.bringup.spec import NODE_STOP_GRACE, RECORDER, RECORDER_STOP_GRACE, GraphSpec, namespace_args

if TYPE_CHECKING:
    from hexrotor_control.runner.run import RunResult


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
    return [sys.executable, "-m", "hexrotor_control.tools.bringup.keep_awake"]


def stop_recorder(spec: GraphSpec, recorder: subprocess.Popen, published: dict[str, int], grace: float = RECORDER_STOP_GRACE) -> bool:
    """Stop the recorder's process once the bag holds ``published`` (messages per topic); True as soon as the bag is complete.

    The counts go to :meth:`GraphSpec.stop_counts_file` first: the recorder then finishes the
    bag the moment it holds them all instead of after a quiet spell, and writes its stats
    file once the bag is complete. That file is waited for, not the process's exit (its
    interpreter's teardown): the caller reaps the process later (``recorder.wait()``). False
    when the process ended without that file, or was killed after ``grace`` s.
    """
    path = spec.stop_counts_file()
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(published), encoding="utf-8")
    os.replace(tmp, path)
    stats = spec.stats_file(RECORDER)
    if recorder.poll() is None:
        recorder.send_signal(signal.SIGINT)
    end = time.monotonic() + grace
    while not stats.exists():
        if recorder.poll() is not None:
            return stats.exists()
        if time.monotonic() > end:
            recorder.kill()
            recorder.wait()
            return False
        time.sleep(0.002)  # the recorder finishes the bag on the other CPU
    return True


def stop(procs: dict[str, subprocess.Popen], grace: float = 5.0, signal_first: bool = True) -> None:
    """SIGINT every live child (unless not ``signal_first``: they are ending already), then SIGKILL what is still alive after ``grace`` seconds."""
    for p in procs.values():
        if signal_first and p.poll() is None:
            p.send_signal(signal.SIGINT)
    end = time.monotonic() + grace
    for p in procs.values():
        try:
            p.wait(timeout=max(0.0, end - time.monotonic()))
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()


def _published(spec: GraphSpec, nodes: list[str]) -> dict[str, int]:
    """Messages published per topic by ``nodes``, from the stats files they wrote as they left (a node killed wrote none)."""
    out: dict[str, int] = {}
    for name in nodes:
        try:
            st = json.loads(spec.stats_file(name).read_text(encoding="utf-8"))
        except (OSError, ValueError):
            continue
        for topic, n in st.get("published", {}).items():
            out[topic] = out.get(topic, 0) + n
    return out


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

    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id))
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain_id, args=spec.context_args(MONITOR))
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
        expected = spec.resolved().scenario.duration * spec.resolved().loops.attitude_rate
        if code == 0:
            drain(ex, [mon], [round(expected) if spec.lockstep else None])
        _mark(timeline, "the monitor's backlog drained")
    except KeyboardInterrupt:
        print("interrupted: stopping the graph", file=sys.stderr)
        code = 130
    finally:
        # the flight's nodes first: each leaves once its readers acknowledged what it published,
        # and its stats say how much that was; then the recorder, told those counts, finishes
        # the bag once it holds them all (the sim left at its end the same way)
        stop({n: p for n, p in procs.items() if n != RECORDER}, grace=NODE_STOP_GRACE)
        if RECORDER in procs:
            complete = stop_recorder(spec, procs[RECORDER], _published(spec, [n for n in procs if n != RECORDER]))
            stop({RECORDER: procs[RECORDER]}, grace=RECORDER_STOP_GRACE, signal_first=not complete)
        stop(helpers)
        os.sched_setaffinity(0, own_cpus)
        _mark(timeline, "graph stopped: node processes exited, bag closed")
    stats = []
    for name in spec.nodes():
        f = spec.stats_file(name)
        if f.exists():
            stats.append(json.loads(f.read_text(encoding="utf-8")))
    result = score(mon, spec) if code == 0 else None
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


def standby_recorder(domain_id: int) -> subprocess.Popen:
    """The recorder's process, started now with ``ARGS_ON_STDIN`` (``graph.process``): it imports while the bringup does, then waits for its arguments."""
    from hexrotor_control.graph.process import ARGS_ON_STDIN

    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id))
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    return start_process([sys.executable, "-m", f"hexrotor_control.graph.nodes.{RECORDER}", ARGS_ON_STDIN], env, stdin=subprocess.PIPE, text=True)
