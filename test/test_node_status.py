"""A node started by hand says what it is doing from its first second, on ``/diagnostics``."""

import time

import pytest

pytest.importorskip("rclpy")

from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402
from nav_msgs.msg import Odometry  # noqa: E402

from hexrotor_control.graph.messages import odometry_bytes  # noqa: E402
from hexrotor_control.graph.process import make_executor  # noqa: E402
from hexrotor_control.graph.qos import LOCKSTEP_QOS  # noqa: E402
from hexrotor_control.tools.bringup.spec import GraphSpec  # noqa: E402


def _spin_until(executor, cond, timeout=15.0):
    end = time.monotonic() + timeout
    while not cond() and time.monotonic() < end:
        executor.spin_once(timeout_sec=0.05)
    return cond()


@pytest.mark.parametrize("node_name", ["position_node", "attitude_node"])
def test_controller_started_alone_logs_its_law_and_reports_what_it_waits_for(node_name, ros_context, capfd):
    from rclpy.node import Node

    from hexrotor_control.tools.bringup.composed import node_class

    # the bringup's parameters without the bringup: no sim, no observers (as `ros2 run` with the preset files); the probe stands in for the sim
    spec = GraphSpec("helix", params="bounded", parameters={node_name: {"observers": 0, "extra_publishers": "probe"}})
    node = node_class(node_name)(context=ros_context, cli_args=spec.ros_args(node_name))
    probe = Node("probe", context=ros_context)
    heard: list[tuple[int, str, str]] = []
    probe.create_subscription(DiagnosticArray, "/diagnostics", lambda m: heard.extend((m.header.stamp.sec, s.name, s.message) for s in m.status), 10)
    odom = probe.create_publisher(Odometry, "odometry", LOCKSTEP_QOS)
    ex = make_executor("single", ros_context)
    ex.add_node(node)
    ex.add_node(probe)
    try:
        law = "ta_smrc (bounded preset)" if node_name == "position_node" else "ga_stsmc (paper = bounded preset)"  # bounded changes only the position law
        err = capfd.readouterr().err
        assert f"law {law}" in err and "lockstep, sim time (/clock)" in err, err
        assert _spin_until(ex, lambda: node_name in {n for _, n, _ in heard})  # within a second or so, with no input at all
        assert heard[0][1:] == (node_name, "waiting for odometry")
        assert heard[0][0] == 0  # no /clock yet: sim time 0
        assert _spin_until(ex, lambda: odom.get_subscription_count() >= 1)
        odom.publish(odometry_bytes(0, [0.0, 0.0, 0.0], [0.0] * 3, [0.0, 0.0, 0.0, 1.0], [0.0] * 3))
        second = "waiting for a reference" if node_name == "position_node" else "waiting for a setpoint"
        assert _spin_until(ex, lambda: heard[-1][2] == second), heard
        # counted like every other message (the first, at start, went out before the probe matched: no observers to wait for)
        assert node.published["/diagnostics"] >= len(heard)
        assert all(n == 0 for t, n in node.published.items() if t != "/diagnostics")  # nothing computed without inputs
    finally:
        ex.shutdown()
        node.destroy_node()
        probe.destroy_node()


def test_trajectory_and_sim_say_what_they_wait_for(ros_context, capfd):
    from rclpy.node import Node

    from hexrotor_control.tools.bringup.composed import node_class

    spec = GraphSpec("helix", params="bounded", parameters={"sim_node": {"observers": 0}, "trajectory_node": {"observers": 0}})
    sim = node_class("sim_node")(context=ros_context, cli_args=spec.ros_args("sim_node"))
    traj = node_class("trajectory_node")(context=ros_context, cli_args=spec.ros_args("trajectory_node"))
    probe = Node("probe", context=ros_context)
    heard: dict[str, str] = {}
    probe.create_subscription(DiagnosticArray, "/diagnostics", lambda m: heard.update((s.name, s.message) for s in m.status), 10)
    ex = make_executor("single", ros_context)
    ex.add_node(sim)
    ex.add_node(traj)
    ex.add_node(probe)
    try:
        err = capfd.readouterr().err
        assert "[sim_node]: scenario 'helix' (10 s): plant RK4 at 1 ms, ticks at 250 Hz, lockstep" in err, err
        assert "[trajectory_node]: scenario 'helix' (10 s): reference at 50 Hz on the odometry ticks, lockstep, sim time (/clock)" in err, err
        assert _spin_until(ex, lambda: {"sim_node", "trajectory_node"} <= set(heard))
        assert heard["sim_node"] == "waiting for 3 subscribers on odometry (1 matched) and 0 observers (0 ready)"  # the trajectory node
        assert heard["trajectory_node"] == "waiting for odometry"
        assert not sim.started
    finally:
        ex.shutdown()
        sim.destroy_node()
        traj.destroy_node()
        probe.destroy_node()


def test_status_goes_to_absolute_diagnostics_named_with_the_namespace(ros_context):
    from hexrotor_control.graph.nodes.monitor import Monitor, expected_topics
    from hexrotor_control.tools.bringup.composed import node_class
    from hexrotor_control.tools.bringup.spec import namespace_args

    spec = GraphSpec("helix", params="bounded", namespace="uav1", parameters={"position_node": {"observers": 0}})
    node = node_class("position_node")(context=ros_context, cli_args=spec.ros_args("position_node"))
    own = Monitor(expected_topics(False), context=ros_context, cli_args=namespace_args("uav1"))
    other = Monitor(expected_topics(False), context=ros_context, cli_args=namespace_args("uav2"))
    ex = make_executor("single", ros_context)
    for n in (node, own, other):
        ex.add_node(n)
    try:
        assert node.diag_pub.topic_name == "/diagnostics"  # what diagnostic_aggregator, rqt_robot_monitor and Foxglove read
        assert _spin_until(ex, lambda: own.modes)
        assert {name for name, *_ in own.modes} == {"uav1/position_node"}
        assert not other.modes  # another vehicle's monitor keeps only its own nodes' statuses
    finally:
        ex.shutdown()
        for n in (node, own, other):
            n.destroy_node()
