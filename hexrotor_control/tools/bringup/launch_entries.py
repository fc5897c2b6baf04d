"""What a launcher starts for a graph, per node: executable, name, namespace, parameter files, overrides, remappings.

One description of the node processes of a :class:`GraphSpec`, used by ``hexrotor-bringup``
(each node's ``--ros-args``) and by the ROS 2 launch file ``launch/hexrotor.launch.py``
(its ``Node`` actions), so both start the same nodes with the same parameters.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

import yaml

from hexrotor_control.laws.params import DEFAULT_PRESET, nest

if TYPE_CHECKING:
    from hexrotor_control.tools.run_config import RunConfig


class GraphSpec(Protocol):
    """What :func:`node_entry` reads of a :class:`~hexrotor_control.tools.bringup.spec.GraphSpec` (which builds its nodes' arguments here)."""

    namespace: str

    def resolved(self) -> RunConfig:
        """The run: scenario, parameter files, loop configuration."""

    def nodes(self) -> list[str]:
        """Every node to start, in order."""

    def overrides(self, node: str) -> dict[str, object]:
        """A node's parameters on top of the preset's files."""

    def niceness(self, node: str) -> int:
        """A node's scheduling niceness."""

    def cpus(self, node: str) -> set[int] | None:
        """The CPUs a node may run on (None: any)."""


PACKAGE = "hexrotor_control"
ENCLAVE_ROOT = "/hexrotor"
MONITOR = "monitor"  # the bringup's monitor node (its own process's enclave with --multi-process)
COMPOSITION = "graph"  # the enclave of the one-process composition (one DDS participant for every node in it)
#: Overrides only the bringup sets: where a node writes its counts and where the recorder reads the stopper's.
BRINGUP_ONLY = ("stats_file", "stop_counts_file")
#: The launch file's arguments (``ros2 launch ... name:=value``): the bringup's, with their defaults and help.
LAUNCH_ARGUMENTS: tuple[tuple[str, str, str], ...] = (
    ("scenario", "helix", "shipped scenario name or path to a scenario YAML"),
    ("position_controller", "", "position law (empty: the preset's)"),
    ("attitude_controller", "", "attitude law (empty: the preset's)"),
    ("params", DEFAULT_PRESET, "preset (bounded, paper, settling, tuned: the pair's overlay) or a params YAML"),
    ("namespace", "", "namespace of every node and topic, e.g. uav1"),
    ("record", "", "record a rosbag2 MCAP bag of every topic into this folder (empty: no recording)"),
    ("real_time", "false", "true: 1x wall clock instead of lockstep"),
)


@dataclass(frozen=True)
class NodeEntry:
    """One node process of a graph, as a launcher starts it."""

    executable: str  # the console script in lib/hexrotor_control (``ros2 run hexrotor_control <executable>``)
    name: str
    namespace: str  # "" or "/uav1"
    parameter_files: tuple[Path, ...]  # the preset's files, each on top of the one before
    parameters: dict[str, object] = field(default_factory=dict)  # on top of the files (dotted names)
    remappings: tuple[tuple[str, str], ...] = ()
    niceness: int = 0
    cpus: tuple[int, ...] | None = None  # None: wherever the scheduler puts it
    enclave: str = ""  # its SROS2 enclave (:func:`enclave_name`), used when ROS_SECURITY_ENABLE=true

    def ros_args(self, overrides_file: Path, enclave: bool = True) -> list[str]:
        """``--ros-args ...``: namespace, ``--enclave`` (if ``enclave``), remappings, parameter files, then ``overrides_file`` (:func:`overrides_yaml`)."""
        args = ["--ros-args"]
        if self.namespace:
            args += ["-r", f"__ns:={self.namespace}"]
        if enclave and self.enclave:
            args += ["--enclave", self.enclave]
        for src, dst in self.remappings:
            args += ["-r", f"{src}:={dst}"]
        for f in self.parameter_files:
            args += ["--params-file", str(f)]
        return [*args, "--params-file", str(overrides_file)]


def enclave_name(namespace: str, node: str) -> str:
    """``/hexrotor[/<namespace>]/<node>``: the SROS2 enclave of one node process (``--enclave``; the policy: :mod:`.security_policy`)."""
    ns = namespace.strip("/")
    return "/".join([ENCLAVE_ROOT, *([ns] if ns else []), node])


def overrides_yaml(entry: NodeEntry) -> str:
    """The overrides as a params file keyed ``/**/<node>``, to be passed last.

    In rclpy a node-specific entry of a file beats a global ``-p name:=value`` (or a launch
    file's ``/**`` dictionary), so an override must be a node-specific entry of a later file.
    """
    return yaml.safe_dump({f"/**/{entry.name}": {"ros__parameters": nest(entry.parameters)}})


def node_entry(spec: GraphSpec, node: str, launcher: bool = False) -> NodeEntry:
    """One node process of ``spec``: the run's parameter files (resolved once), :meth:`GraphSpec.overrides`, niceness and CPUs.

    ``launcher``: for a launcher other than the bringup (``ros2 launch``), without the
    bringup's own plumbing (:data:`BRINGUP_ONLY`).
    """
    ns = f"/{spec.namespace.strip('/')}" if spec.namespace.strip("/") else ""
    files = spec.resolved().params_files
    params = spec.overrides(node)
    if launcher:
        params = {k: v for k, v in params.items() if k not in BRINGUP_ONLY}
    cpus = spec.cpus(node)
    placed = tuple(sorted(cpus)) if cpus else None
    return NodeEntry(node, node, ns, files, params, (), spec.niceness(node), placed, enclave_name(spec.namespace, node))


def node_entries(spec: GraphSpec, launcher: bool = False) -> list[NodeEntry]:
    """Every node process of ``spec`` (:meth:`GraphSpec.nodes`), in start order (:func:`node_entry`)."""
    return [node_entry(spec, node, launcher) for node in spec.nodes()]
