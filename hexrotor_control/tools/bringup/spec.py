"""What to start: :class:`GraphSpec` (scenario, laws, parameter files, namespace, time mode) and the node names.

The bringup (:mod:`hexrotor_control.tools.cli.bringup`), the reproduction, the benchmarks and the
tests start a graph from it, one process per node (:mod:`.processes`) or composed in one
(:mod:`.composed`).
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from hexrotor_control.tools.bringup.launch_entries import LAUNCH_ARGUMENTS, enclave_name, node_entry, overrides_yaml

if TYPE_CHECKING:
    from hexrotor_control.tools.run_config import RunConfig
    from hexrotor_sim.scenarios.schema import Scenario

# the laws (numba, scipy) and the scenarios (sympy) are imported where they are used: a
# process that only starts others (the bringup's first moments, its figure workers) stays light

NODES = ("sim_node", "trajectory_node", "position_node", "attitude_node")
RECORDER = "recorder_node"
#: How long a stopped recorder may take before it is killed: it drains up to ``recorder_node.DRAIN_CAP_COUNTED`` (30 s), then finishes the bag
RECORDER_STOP_GRACE = 40.0
#: How long a stopped node process may take before it is killed: it waits up to ``graph.node.DELIVERY_WAIT`` (10 s) for its readers' acknowledgements
NODE_STOP_GRACE = 20.0
FOXGLOVE = "foxglove_node"
#: Niceness of the nodes below the 250 Hz loop's rate, on the wall clock (:meth:`GraphSpec.niceness`).
SLOW_NODE_NICENESS = {"trajectory_node": 10, "position_node": 10, RECORDER: 10, FOXGLOVE: 19}  # the viewer yields to every node of the flight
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
    preset: str = ""  # the preset's name for the bag's summary (empty: ``params``)
    foxglove: int | None = None  # port of a live Foxglove WebSocket server (foxglove_node; 0: any free port), None = none
    run: RunConfig | None = field(default=None, repr=False, compare=False)  # the fields above resolved (see resolved())
    _tmp: tempfile.TemporaryDirectory | None = field(default=None, init=False, repr=False)
    _resolved_from: tuple | None = field(default=None, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if self.run is not None:  # the command resolved the run: the fields name what it holds
            r = self.run
            self.scenario, self.params = r.scenario_source, r.params
            self.position_controller, self.attitude_controller = r.position_controller, r.attitude_controller
            self.preset = self.preset or r.preset_label
            self._resolved_from = self._inputs()

    @classmethod
    def from_run(cls, run: RunConfig, namespace: str = "", **layout) -> GraphSpec:  # noqa: ANN003
        """The graph of a resolved run (:func:`hexrotor_control.tools.run_config.resolve_run`); ``layout``: the other fields."""
        return cls(namespace=namespace, run=run, **layout)

    def _inputs(self) -> tuple:
        return (self.scenario, self.params, self.position_controller, self.attitude_controller, self.preset)

    def resolved(self) -> RunConfig:
        """The run: the one given, or the fields resolved once (again only if they change)."""
        if self.run is None or self._resolved_from != self._inputs():
            from hexrotor_control.tools.run_config import resolve

            self.run = resolve(self.scenario, self.params, self.position_controller, self.attitude_controller, self.preset)
            self._resolved_from = self._inputs()
        return self.run

    @property
    def preset_label(self) -> str:
        """The preset as the bag's summary names it."""
        return self.preset or self.params

    def scenario_param(self) -> str:
        """The nodes' ``scenario`` parameter: a shipped name as is, a file as an absolute path (the nodes may run elsewhere)."""
        return str(Path(self.scenario).resolve()) if Path(self.scenario).suffix else self.scenario

    def loaded_scenario(self) -> Scenario:
        """The run's scenario (:meth:`resolved`)."""
        return self.resolved().scenario

    def control_nodes(self) -> list[str]:
        """Nodes of the control graph (no position node when the position loop is off)."""
        sc = self.loaded_scenario()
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
        The live viewer (foxglove_node) yields to every node of the flight in both modes.
        """
        if node == FOXGLOVE:
            return SLOW_NODE_NICENESS[FOXGLOVE]
        return 0 if self.lockstep else SLOW_NODE_NICENESS.get(node, 0)

    def cpus(self, node: str) -> set[int] | None:
        """CPUs a node's process may run on (None: wherever the scheduler puts it).

        On the wall clock, with two CPUs or more, the 250 Hz chain (sim and attitude node) runs
        on the first CPU this process may use and every other node (and the bringup's
        monitor) on the rest, so the 50 Hz nodes' bursts on the position grid never stand
        between a tick's odometry and its rotor command (measured: ``docs/performance_notes.md``,
        item 6). Lockstep, a single CPU and ``pin_cpus=False`` (``--no-pin-cpus``: several graphs on one machine) leave it to
        the scheduler.
        """
        if self.lockstep or not self.pin_cpus:
            return None
        avail = sorted(os.sched_getaffinity(0))
        if len(avail) < 2:
            return None
        return {avail[0]} if node in FAST_NODES else set(avail[1:])

    def awake_cpus(self) -> set[int] | None:
        """The CPU a ``SCHED_IDLE`` busy loop keeps out of idle while the graph runs (:mod:`hexrotor_control.tools.bringup.keep_awake`), None for none.

        On the wall clock with the 250 Hz chain pinned (:meth:`cpus`) and ``keep_awake``
        (``--no-keep-cpu-awake`` turns it off): the chain's CPU, so that a virtual machine's
        halted vCPU need not wait for the host to wake it for the tick's timer (measured:
        ``docs/performance_notes.md``, item 6). It costs one CPU's worth of CPU time for as
        long as the graph runs.
        """
        return self.cpus("sim_node") if self.keep_awake else None

    def stats_file(self, node: str) -> Path:
        """Where a node writes its publication counts at shutdown."""
        return self._dir() / f"{node}.stats.json"

    def stop_counts_file(self) -> Path:
        """Where the bringup writes what the graph published before it stops the recorder (:func:`.processes.stop_recorder`)."""
        return self._dir() / f"{RECORDER}.stop.json"

    def _dir(self) -> Path:
        if self._tmp is None:
            self._tmp = tempfile.TemporaryDirectory(prefix="hexrotor-bringup-")
        return Path(self._tmp.name)

    def overrides(self, node: str) -> dict[str, object]:
        """Parameters the bringup sets for one node on top of the preset's files."""
        if node == FOXGLOVE:  # a viewer, not an observer: the graph never waits for it
            return {"port": int(self.foxglove or 0), **self.parameters.get(node, {})}
        sets: dict[str, object] = {"stats_file": str(self.stats_file(node)), "observers": self.observers, "viewers": int(self.foxglove is not None)}
        if node == RECORDER:
            from hexrotor_control.graph.nodes.monitor import expected_topics

            sets.update(use_sim_time=True, output_dir=str(Path(self.record).resolve()), bag_name=self.bag_name, observers=0, viewers=0)
            sets["stop_counts_file"] = str(self.stop_counts_file())
            sc = self.loaded_scenario()
            sets["expect_topics"] = ",".join(expected_topics(sc.is_attitude_only))
            sets["graph_nodes"] = ",".join([*self.control_nodes(), RECORDER, "monitor"])  # the bag holds the graph's messages, an intruder's are counted
            run = self.resolved()
            info = {"scenario": sc.name, "position_controller": run.position_law, "attitude_controller": run.attitude_law, "params": self.preset_label}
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

    def ros_args(self, node: str, enclave: bool = True) -> list[str]:
        """``--ros-args ...`` for one node, as the launch file has it (:func:`.launch_entries.node_entry`).

        Namespace, the node's SROS2 enclave (a process's: not for a node composed in a
        process, whose context has the composition's), the preset's files, then the overrides
        in a generated file keyed ``/**/<node>`` and passed last (:func:`.launch_entries.overrides_yaml`).
        """
        entry = node_entry(self, node)
        path = self._dir() / f"{node}.yaml"
        path.write_text(overrides_yaml(entry), encoding="utf-8")
        return entry.ros_args(path, enclave)

    def context_args(self, process: str) -> list[str]:
        """``rclpy.init`` arguments of a process of the bringup's own: its SROS2 enclave (``monitor``, or ``graph`` for the composition)."""
        return ["hexrotor-bringup", "--ros-args", "--enclave", enclave_name(self.namespace, process)]


def namespace_args(namespace: str) -> list[str]:
    """``--ros-args -r __ns:=/<namespace>`` (nothing for the root namespace)."""
    return ["--ros-args", "-r", f"__ns:=/{namespace.strip('/')}"] if namespace.strip("/") else []


def launch_spec(arguments: Mapping[str, str]) -> GraphSpec:
    """The :class:`GraphSpec` of the launch file's arguments (:data:`LAUNCH_ARGUMENTS`, as text); no monitor: the bringup's own."""
    a = {name: str(arguments.get(name, default)) for name, default, _ in LAUNCH_ARGUMENTS}
    real_time = a["real_time"].strip().lower() in ("true", "1", "yes", "on")
    return GraphSpec(
        a["scenario"],
        a["position_controller"] or None,
        a["attitude_controller"] or None,
        a["params"],
        a["namespace"],
        lockstep=not real_time,
        record=a["record"] or None,
        monitor=False,
        command_line="ros2 launch hexrotor_control hexrotor.launch.py " + " ".join(f"{k}:={v}" for k, v in arguments.items()),
    )
