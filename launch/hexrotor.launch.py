"""The hexrotor node graph as a ROS 2 launch file: ``ros2 launch hexrotor_control hexrotor.launch.py``.

Starts the nodes ``hexrotor-bringup`` starts, one process each, with the same parameter files
and overrides (both are built from :func:`hexrotor_control.tools.bringup.launch_entries.node_entries`),
for the same arguments::

    ros2 launch hexrotor_control hexrotor.launch.py scenario:=helix params:=tuned record:=bags/

Arguments: ``scenario``, ``position_controller``, ``attitude_controller``, ``params``,
``namespace``, ``record`` (a folder: adds the recorder), ``real_time`` (``true``: 1x wall clock
instead of lockstep). Each node runs in its SROS2 enclave (``/hexrotor[/<namespace>]/<node>``,
used when ``ROS_SECURITY_ENABLE=true``: ``docs/ros.md``, secure mode). When the sim has flown its scenario, the launch shuts down: every node
gets SIGINT and the recorder finishes its bag. The bringup's own extras (its monitor and
metrics table, the figures, the keep-awake loop) are not part of it: ``hexrotor-analyze`` reads
the bag.

Runs only on a ROS 2 machine: ``launch`` and ``launch_ros`` come with ROS 2 and are not on
PyPI (``test/test_launch_file.py`` runs this file against stand-ins for them).
"""

import tempfile
from pathlib import Path

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, OpaqueFunction, Shutdown
from launch_ros.actions import Node

from hexrotor_control.tools.bringup.launch_entries import LAUNCH_ARGUMENTS, PACKAGE, node_entries, overrides_yaml
from hexrotor_control.tools.bringup.spec import launch_spec


def _prefix(niceness: int, cpus: tuple[int, ...] | None) -> str | None:
    """``taskset``/``nice`` in front of a node's command: the bringup's CPU placement and niceness."""
    parts = ([f"taskset -c {','.join(map(str, cpus))}"] if cpus else []) + ([f"nice -n {niceness}"] if niceness else [])
    return " ".join(parts) or None


def _nodes(context) -> list:  # noqa: ANN001
    spec = launch_spec({name: context.launch_configurations.get(name, default) for name, default, _ in LAUNCH_ARGUMENTS})
    folder = Path(tempfile.mkdtemp(prefix="hexrotor-launch-"))  # read by the nodes as they start, after this returns
    actions = []
    for entry in node_entries(spec, launcher=True):
        overrides = folder / f"{entry.name}.yaml"
        overrides.write_text(overrides_yaml(entry), encoding="utf-8")
        actions.append(
            Node(
                package=PACKAGE,
                executable=entry.executable,
                name=entry.name,
                namespace=entry.namespace,
                parameters=[*map(str, entry.parameter_files), str(overrides)],
                ros_arguments=["--enclave", entry.enclave],  # its SROS2 identity and permissions when ROS_SECURITY_ENABLE=true
                remappings=list(entry.remappings),
                prefix=_prefix(entry.niceness, entry.cpus),
                output="screen",
                on_exit=Shutdown(reason="the sim flew its scenario") if entry.name == "sim_node" else None,
            )
        )
    return actions


def generate_launch_description() -> LaunchDescription:
    """The launch arguments, then the graph's nodes for their values."""
    args = [DeclareLaunchArgument(name, default_value=default, description=text) for name, default, text in LAUNCH_ARGUMENTS]
    return LaunchDescription([*args, OpaqueFunction(function=_nodes)])
