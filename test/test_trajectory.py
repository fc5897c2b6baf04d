"""Reference generation: minimum-jerk goal moves, and the trajectory node taking a command/pose."""

import numpy as np
import pytest

from hexrotor_control.laws.trajectory import MinimumJerk
from hexrotor_control.laws.types import PositionReference


def test_minimum_jerk_is_rest_to_rest_and_reaches_the_goal():
    start = PositionReference(np.array([1.0, 0.0, 1.0]), yaw=3.0)
    mj = MinimumJerk(start, np.array([3.0, 2.0, 1.5]), -3.0, t0=2.0, max_speed=1.0)
    a, b = mj(2.0), mj(2.0 + mj.duration)
    np.testing.assert_allclose(a.position, start.position)
    np.testing.assert_allclose(b.position, [3.0, 2.0, 1.5])
    for r in (a, b):
        assert np.abs(r.velocity).max() < 1e-12 and np.abs(r.acceleration).max() < 1e-12
    peak = max(np.linalg.norm(mj(2.0 + s * mj.duration).velocity) for s in np.linspace(0, 1, 201))
    assert peak == pytest.approx(1.0, rel=1e-3)  # the duration is set by the peak speed
    assert abs((b.yaw - (-3.0) + np.pi) % (2 * np.pi) - np.pi) < 1e-12  # the short way across +-pi


def test_trajectory_node_flies_to_a_command_pose_goal(ros_context):
    from geometry_msgs.msg import PoseStamped
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from trajectory_msgs.msg import MultiDOFJointTrajectory

    from hexrotor_control.graph.messages import odometry_msg
    from hexrotor_control.graph.nodes.trajectory_node import TrajectoryNode
    from hexrotor_control.graph.qos import LOCKSTEP_QOS
    from hexrotor_control.graph.series import trajectory_reference

    # the probe is the sim (odometry) and a user's teleop node (goals): admitted by name
    traj = TrajectoryNode(context=ros_context, cli_args=["--ros-args", "-p", "scenario:=helix", "-p", "extra_publishers:=probe"])
    probe = Node("probe", context=ros_context)
    refs = {}
    probe.create_subscription(
        MultiDOFJointTrajectory, "command/trajectory", lambda m: refs.__setitem__(m.header.stamp.sec * 10**9 + m.header.stamp.nanosec, m), LOCKSTEP_QOS
    )
    odom = probe.create_publisher(type(odometry_msg(0, [0, 0, 0], [0, 0, 0], [0, 0, 0, 1], [0, 0, 0])), "odometry", LOCKSTEP_QOS)
    goal = probe.create_publisher(PoseStamped, "command/pose", LOCKSTEP_QOS)
    ex = SingleThreadedExecutor(context=ros_context)
    ex.add_node(traj)
    ex.add_node(probe)
    try:

        def tick(ns):
            odom.publish(odometry_msg(ns, [0, 0, 0], [0, 0, 0], [0, 0, 0, 1], [0, 0, 0]))
            for _ in range(50):
                ex.spin_once(timeout_sec=0.02)
                if ns in refs:
                    return trajectory_reference(refs[ns])
            raise AssertionError(f"no reference for tick {ns}")

        for _ in range(100):  # discovery
            ex.spin_once(timeout_sec=0.02)
        first = tick(0)
        np.testing.assert_allclose(first.position, [0.0, 0.0, 0.0], atol=1e-12)  # the helix starts at the origin
        g = PoseStamped()
        g.pose.position.x, g.pose.position.y, g.pose.position.z = 0.5, -0.5, 1.0
        g.pose.orientation.w = 1.0
        goal.publish(g)
        for _ in range(20):
            ex.spin_once(timeout_sec=0.02)
        assert traj.goal is not None
        t_end = traj.goal.duration

        def tick_to(k):  # lockstep ticks in order: steps of 0.4 s (a jump beyond inputs.future_tolerance is refused)
            for j in range(20, k, 20):
                tick(j * 20_000_000)
            return tick(k * 20_000_000)

        mid = tick_to(round(0.5 * t_end / 0.02))
        end = tick_to(round((t_end + 0.2) / 0.02))
        np.testing.assert_allclose(end.position, [0.5, -0.5, 1.0], atol=1e-9)
        assert 0.2 < np.linalg.norm(mid.position - np.array([0.5, -0.5, 1.0])) < 1.0  # on its way
        assert np.abs(end.velocity).max() < 1e-9
    finally:
        ex.shutdown()
        traj.destroy_node()
        probe.destroy_node()
