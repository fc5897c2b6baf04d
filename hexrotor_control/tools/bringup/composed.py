"""The composed graph: every node in this process on one executor (:class:`InProcessGraph`, :func:`run_single_process`)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from collections.abc import Callable
from typing import TYPE_CHECKING

from hexrotor_control.tools.bringup.launch_entries import COMPOSITION
from hexrotor_control.tools.bringup.monitoring import drain, score
from hexrotor_control.tools.bringup.processes import start_process, stop, stop_recorder
from hexrotor_control.tools.bringup.report import Timeline, _mark, describe_exit, traffic
from hexrotor_control.tools.bringup.spec import FOXGLOVE, RECORDER, RECORDER_STOP_GRACE, GraphSpec, namespace_args

if TYPE_CHECKING:
    from rclpy.context import Context

    from hexrotor_control.runner.run import RunResult


def node_class(name: str):  # noqa: ANN201
    """The node class of a node module (for in-process graphs)."""
    from hexrotor_control.graph.nodes import attitude_node, position_node, recorder_node, sim_node, trajectory_node

    if name == FOXGLOVE:
        from hexrotor_control.graph.nodes.foxglove_node import FoxgloveNode

        return FoxgloveNode
    return {
        RECORDER: recorder_node.RecorderNode,
        "sim_node": sim_node.SimNode,
        "trajectory_node": trajectory_node.TrajectoryNode,
        "position_node": position_node.PositionNode,
        "attitude_node": attitude_node.AttitudeNode,
    }[name]


class InProcessGraph:
    """Every node of one or more vehicles in this process, on one executor (the bringup's default, the tests).

    ``apart``: nodes of the specs that run elsewhere (the bringup starts the recorder
    as a process of its own) and are not built here.
    """

    def __init__(self, specs: list[GraphSpec], context: Context, executor: str = "events", monitor: bool = True, apart: tuple[str, ...] = ()) -> None:
        from hexrotor_control.graph.nodes.monitor import Monitor, expected_topics
        from hexrotor_control.graph.process import freeze_heap, make_executor

        self.context = context
        self.executor = make_executor(executor, context)
        self.nodes = []
        self.sims = []
        self.monitors = []
        for spec in specs:
            for name in spec.nodes():
                if name in apart:
                    continue
                if name == "sim_node":
                    spec.parameters.setdefault(name, {})["exit_at_end"] = False  # this process keeps running
                node = node_class(name)(context=context, cli_args=spec.ros_args(name, enclave=False))
                node.built_at = time.monotonic()
                self.nodes.append(node)
                if name == "sim_node":
                    self.sims.append(node)
            if monitor:
                ns = namespace_args(spec.namespace)
                mon = Monitor(expected_topics(spec.loaded_scenario().is_attitude_only), context=context, cli_args=ns)
                self.monitors.append(mon)
                self.nodes.append(mon)
        for n in self.nodes:
            self.executor.add_node(n)
        freeze_heap()  # as a node process does once its node is built: no full collection walks the start-up heap mid-flight

    def spin_until_done(self, timeout: float = 600.0, alive: Callable[[], bool] | None = None, started: Callable[[], None] | None = None) -> bool:
        """Spin until every sim finished its scenario; False on timeout, or as soon as ``alive()`` (the nodes apart) is False.

        ``started``: called once, when every sim's first tick has been answered (the start-up is over).
        """
        end = time.monotonic() + timeout
        while not all(s.finished for s in self.sims):
            if time.monotonic() > end or (alive is not None and not alive()):
                return False
            self.executor.spin_once(timeout_sec=0.1)
            if started is not None and all(s.vehicle.tick > 0 for s in self.sims):
                started()
                started = None
        drain(self.executor, self.monitors, [s.vehicle.tick for s in self.sims], idle=1.0)
        self.drain_recorders()
        return True

    def drain_recorders(self, idle: float = 1.0, cap: float = 60.0) -> None:
        """Spin until each recorder in this process holds every message published here, or none arrived for ``idle`` s.

        On one executor the recorder's callbacks take turns with everyone else's: once the
        monitors hold every tick, a loaded recorder can still have messages of other topics
        on their way (the monitors do not wait for it), and closing it then lost them.
        """
        if not any(hasattr(n, "recorded") for n in self.nodes):
            return
        end = time.monotonic() + cap
        last, last_change = -1, time.monotonic()
        while time.monotonic() < end:
            stats = self.stats()
            if traffic(stats)[1]:
                return
            got = sum(sum(st.get("recorded", {}).values()) for st in stats)
            if got != last:
                last, last_change = got, time.monotonic()
            elif time.monotonic() - last_change > idle:
                return
            self.executor.spin_once(timeout_sec=0.05)

    def stats(self) -> list[dict]:
        """Per-node publication (and recording) counts so far."""
        return [n.stats() for n in self.nodes if hasattr(n, "stats")]

    def close(self) -> None:
        """Destroy every node and the executor."""
        self.executor.shutdown()
        for n in self.nodes:
            n.destroy_node()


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
    rclpy.init(context=ctx, domain_id=domain_id, args=spec.context_args(COMPOSITION))  # one participant: the composition's enclave
    graph = InProcessGraph([spec], ctx, executor, apart=(RECORDER,) if recorder else ())  # its monitor announces itself ready
    _mark(timeline, "nodes built in this process" + (f" ({RECORDER} beside it)" if recorder else ""))
    stats: list[dict] = []
    try:
        ok = graph.spin_until_done(timeout, alive=(lambda: recorder.poll() is None) if recorder else None, started=started)
        if recorder is not None and recorder.poll() is not None:
            print(f"error: {RECORDER} (pid {recorder.pid}) {describe_exit(recorder.returncode)}", file=sys.stderr)
        _mark(timeline, "the monitor's backlog drained")
        result = score(graph.monitors[0], spec)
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
