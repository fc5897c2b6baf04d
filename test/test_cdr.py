"""The hand-packed CDR of the per-tick messages against rclpy's own serializer."""

from __future__ import annotations

import math

import pytest
from geometry_msgs.msg import QuaternionStamped, Vector3Stamped
from nav_msgs.msg import Odometry
from rclpy.serialization import deserialize_message, serialize_message
from sensor_msgs.msg import JointState

from hexrotor_control.graph import cdr
from hexrotor_control.graph.checks import odometry_problem, odometry_values_problem, rotor_speeds_problem
from hexrotor_control.graph.messages import motor_msg, odometry_msg, vector_msg
from hexrotor_control.graph.qos import ROTOR_NAMES
from hexrotor_control.graph.series import BYTES_TOPICS, message_values, odometry_arrays, odometry_value_arrays, odometry_values, sample_values

NS = 12_345_678_901
#: lengths 0..9 put every field after a string at each alignment
FRAMES = ["", "w", "wo", "wor", "worl", "world", "world_", "world_f", "base_lin", "base_link"]


def _odometry_fields(m: Odometry) -> tuple:
    lin, ang = m.twist.twist.linear, m.twist.twist.angular
    pp, oo = m.pose.pose.position, m.pose.pose.orientation
    return (pp.x, pp.y, pp.z), (oo.x, oo.y, oo.z, oo.w), (lin.x, lin.y, lin.z), (ang.x, ang.y, ang.z)


@pytest.mark.parametrize("frame", FRAMES)
@pytest.mark.parametrize("child", ["base_link", "b", "body_frame"])
def test_odometry_writer_is_read_back_by_rclpy_as_the_message(frame: str, child: str) -> None:
    ref = odometry_msg(NS, [1.0, -2.0, 3.5], [0.1, 0.2, -0.3], [0.1, 0.2, 0.3, math.sqrt(1 - 0.14)], [0.01, -0.02, 0.03])
    ref.header.frame_id, ref.child_frame_id = frame, child
    p, q, v, w = _odometry_fields(ref)
    data = cdr.OdometryWriter(frame, child).pack(NS, p, q, v, w)
    assert deserialize_message(data, Odometry) == ref
    with pytest.raises(ValueError, match="3 \\+ 4"):
        cdr.OdometryWriter(frame, child).pack(NS, (*p, 0.0), q, v, w)


@pytest.mark.parametrize("frame", FRAMES)
def test_stamped_vector_and_quaternion_writers_match_rclpy(frame: str) -> None:
    ref = vector_msg(NS, frame, (1.5, -2.5, 1e-300))
    data = cdr.Vector3StampedWriter(frame).pack(NS, (1.5, -2.5, 1e-300))
    assert deserialize_message(data, Vector3Stamped) == ref
    q = QuaternionStamped()
    q.header.stamp.sec, q.header.stamp.nanosec, q.header.frame_id = NS // 10**9, NS % 10**9, frame
    q.quaternion.x, q.quaternion.w = 0.6, 0.8
    data = cdr.QuaternionStampedWriter(frame).pack(NS, (0.6, 0.0, 0.0, 0.8))
    assert deserialize_message(data, QuaternionStamped) == q


@pytest.mark.parametrize("names", [ROTOR_NAMES, ["a"], ["abc", "de", "fghij"], []])
@pytest.mark.parametrize("frame", ["base_link", "b", ""])
def test_joint_state_writer_matches_rclpy(names: list[str], frame: str) -> None:
    vel = [100.0 + i for i in range(len(names))]
    ref = JointState()
    ref.header.stamp.sec, ref.header.stamp.nanosec, ref.header.frame_id = NS // 10**9, NS % 10**9, frame
    ref.name, ref.velocity = list(names), vel
    data = cdr.JointStateWriter(frame, names).pack(NS, vel)
    assert deserialize_message(data, JointState) == ref
    with pytest.raises(ValueError, match="velocities"):
        cdr.JointStateWriter(frame, names).pack(NS, [*vel, 1.0])


@pytest.mark.parametrize("frame", FRAMES)
def test_odometry_reader_reads_rclpy_bytes_as_the_checks_and_conversions_see_the_message(frame: str) -> None:
    ref = odometry_msg(-NS, [1.0, -2.0, 3.5], [0.1, 0.2, -0.3], [0.0, 0.0, 0.6, 0.8], [0.01, -0.02, 0.03])
    ref.header.frame_id = frame
    ref.pose.covariance[0], ref.twist.covariance[35] = 0.25, 0.5  # covariances in between do not shift the twist
    data = serialize_message(ref)
    ns, got_frame, child, values = cdr.read_odometry_values(data)
    assert cdr.stamp_ns(data) == ns == -NS
    assert (got_frame, child) == (frame, "base_link")
    assert values == odometry_values(ref)  # what the nodes keep
    limits = {"max_position": 1e4, "max_speed": 100.0, "max_body_rate": 100.0, "quaternion_tolerance": 1e-3}
    assert odometry_values_problem(got_frame, child, values, limits, frame, "base_link") == odometry_problem(ref, limits, frame, "base_link")
    assert odometry_values_problem(got_frame, child, values, limits, "elsewhere", "base_link") == odometry_problem(ref, limits, "elsewhere", "base_link")
    assert odometry_problem(ref, limits, "elsewhere", "base_link") is not None
    for a, b in zip(odometry_value_arrays(values), odometry_arrays(ref)):
        assert (a == b).all()


@pytest.mark.parametrize("names", [ROTOR_NAMES, ["a"], ["abc", "de", "fghij"], []])
def test_joint_velocity_reader_skips_the_names_and_reads_what_rclpy_wrote(names: list[str]) -> None:
    ref = JointState()
    ref.header.stamp.sec, ref.header.stamp.nanosec, ref.header.frame_id = 3, 7, "base_link"
    ref.name, ref.position, ref.velocity = list(names), [0.5] * len(names), [100.0 + i for i in range(len(names))]
    assert cdr.read_joint_velocity(serialize_message(ref)) == (3 * 10**9 + 7, ref.velocity.tolist())
    data = bytearray(serialize_message(ref))
    if names:
        data[32:36] = (10**6).to_bytes(4, "little")  # the first name's length, past the end
        with pytest.raises(cdr.DecodeError):
            cdr.read_joint_velocity(bytes(data))


def test_joint_velocity_reader_reads_the_velocity_between_the_other_sequences() -> None:
    ref = JointState()
    ref.header.stamp.sec, ref.header.stamp.nanosec, ref.header.frame_id = 7, 5, "base_link"
    ref.name, ref.position, ref.velocity, ref.effort = ["a", "bb"], [1.0, 2.0], [], [3.0]
    assert cdr.read_joint_velocity(serialize_message(ref)) == (7 * 10**9 + 5, [])
    ref.velocity, ref.position = [4.0, 5.0], []
    assert cdr.read_joint_velocity(serialize_message(ref)) == (7 * 10**9 + 5, [4.0, 5.0])
    _, speeds = cdr.read_joint_velocity(serialize_message(motor_msg(NS, [1.0, 2.0, float("nan"), 4.0, 5.0, 6.0])))
    assert rotor_speeds_problem(speeds) == "non-finite rotor speed"


def test_joint_velocity_reader_reads_a_layout_it_has_seen_at_once_and_only_that_layout() -> None:
    """The sim's reader remembers a layout by the bytes around the velocities; a sample of the same length laid out otherwise is read field by field."""

    def sample(names: list[str], position: list[float], velocity: list[float]) -> bytes:
        m = JointState()
        m.header.stamp.sec, m.header.frame_id = 2, "base_link"
        m.name, m.position, m.velocity = names, position, velocity
        return serialize_message(m)

    seen = sample(["ab", "cd"], [], [7.0, 8.0])
    assert cdr.read_joint_velocity(seen) == (2 * 10**9, [7.0, 8.0])
    assert cdr.read_joint_velocity(sample(["ab", "cd"], [], [-1.5, 1e300])) == (2 * 10**9, [-1.5, 1e300])  # the layout seen
    swapped = sample(["ab", "cd"], [7.0, 8.0], [])  # the same length, the doubles where the velocities were
    renamed = sample(["xy", "zw"], [], [3.0, 4.0])
    assert len(swapped) == len(renamed) == len(seen)
    assert cdr.read_joint_velocity(swapped) == (2 * 10**9, [])
    assert cdr.read_joint_velocity(renamed) == (2 * 10**9, [3.0, 4.0])
    assert cdr.read_joint_velocity(seen) == (2 * 10**9, [7.0, 8.0])


@pytest.mark.parametrize("frame", FRAMES)
def test_series_values_from_bytes_are_the_message_objects_values(frame: str) -> None:
    """What the monitor and the bag reader take from a sample's bytes equals what the series took from the message object."""
    vec = vector_msg(NS, frame, (1.5, -2.5, 1e-300))
    q = QuaternionStamped()
    q.header.stamp.sec, q.header.stamp.nanosec, q.header.frame_id = NS // 10**9, NS % 10**9, frame
    q.quaternion.x, q.quaternion.y, q.quaternion.z, q.quaternion.w = 0.1, -0.2, 0.3, math.sqrt(1 - 0.14)
    odo = odometry_msg(NS, [1.0, -2.0, 3.5], [0.1, 0.2, -0.3], [0.0, 0.0, 0.6, 0.8], [0.01, -0.02, 0.03])
    odo.header.frame_id = frame
    motor = motor_msg(NS, [100.0, 101.5, 102.0, 103.0, 104.0, 105.25])
    motor.header.frame_id = frame
    cases = {"debug/attitude/torque": vec, "command/thrust": vec, "command/attitude": q, "odometry": odo, "command/motor_speed": motor}
    assert set(BYTES_TOPICS) >= set(cases) and "command/trajectory" not in BYTES_TOPICS
    for topic, msg in cases.items():
        assert sample_values(topic, serialize_message(msg)) == (NS, message_values(topic, msg)), topic
    assert cdr.read_stamped_doubles(serialize_message(q), 4) == (NS, (0.1, -0.2, 0.3, math.sqrt(1 - 0.14)))
    with pytest.raises(cdr.DecodeError):
        cdr.read_stamped_doubles(serialize_message(vec)[:20], 3)
    with pytest.raises(ValueError, match="no fixed layout"):
        sample_values("command/trajectory", b"")


def test_readers_refuse_what_is_not_a_sample_of_their_type() -> None:
    good = serialize_message(odometry_msg(NS, [0.0] * 3, [0.0] * 3, [0.0, 0.0, 0.0, 1.0], [0.0] * 3))
    for bad in (b"", good[:3], b"\x00\x00" + good[2:], b"\x01\x01" + good[2:], good[:100], good[:20]):
        with pytest.raises(cdr.DecodeError):
            cdr.read_odometry_values(bad)
    with pytest.raises(cdr.DecodeError):
        cdr.stamp_ns(good[:8])
    huge = bytearray(serialize_message(motor_msg(NS, [1.0] * 6)))
    huge[28:32] = (10**6).to_bytes(4, "little")  # the name count
    with pytest.raises(cdr.DecodeError):
        cdr.read_joint_velocity(bytes(huge))


def _ours(msg) -> bytes:  # noqa: ANN001
    """The writer's bytes for one of the test's messages (stamp, frames and values taken from it)."""
    ns = msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
    if isinstance(msg, Odometry):
        p, q, v, w = _odometry_fields(msg)
        return cdr.OdometryWriter(msg.header.frame_id, msg.child_frame_id).pack(ns, p, q, v, w)
    if isinstance(msg, JointState):
        return cdr.JointStateWriter(msg.header.frame_id, msg.name).pack(ns, msg.velocity)
    return cdr.Vector3StampedWriter(msg.header.frame_id).pack(ns, (msg.vector.x, msg.vector.y, msg.vector.z))


def test_writers_send_what_fast_dds_sends_for_the_message(ros_context) -> None:
    """A writer's bytes, published, arrive as the length and content Fast DDS sends for the message object (what a bag stores)."""
    import rclpy
    from rclpy.node import Node

    from hexrotor_control.graph.qos import LOCKSTEP_QOS

    js = JointState()
    js.header.frame_id, js.name, js.velocity = "b", ["abc", "de", "fghij"], [1.0, 2.0, 3.0]
    cases = [
        (Odometry, odometry_msg(NS, [1.0, 2.0, 3.0], [0.1, 0.2, 0.3], [0.0, 0.0, 0.6, 0.8], [0.0, 0.1, 0.0])),
        (JointState, motor_msg(NS, [100.0 + i for i in range(6)])),
        (JointState, js),
        (Vector3Stamped, vector_msg(NS, "world", (1.0, 2.0, 3.0))),
    ]
    node = Node("cdr_wire", context=ros_context)
    ex = rclpy.executors.SingleThreadedExecutor(context=ros_context)
    ex.add_node(node)
    got: list[bytes] = []

    def delivered(pub, data) -> bytes:  # noqa: ANN001
        got.clear()
        pub.publish(data)
        for _ in range(100):
            ex.spin_once(timeout_sec=0.05)
            if got:
                return got[0]
        raise AssertionError(f"nothing delivered on {pub.topic_name}")

    try:
        for i, (kind, msg) in enumerate(cases):
            node.create_subscription(kind, f"wire_{i}", got.append, LOCKSTEP_QOS, raw=True)
            pub = node.create_publisher(kind, f"wire_{i}", LOCKSTEP_QOS)
            wire, ours = delivered(pub, msg), delivered(pub, _ours(msg))
            assert len(ours) == len(wire), (kind, len(ours), len(wire))
            assert deserialize_message(ours, kind) == msg
    finally:
        ex.shutdown()
        node.destroy_node()


def test_tf_from_odometry_is_the_dynamic_encoders_tfmessage():
    """The recorder's and foxglove_node's /tf (hand-packed CDR) equals mcap-ros2-support's encoding of the same TFMessage."""
    from mcap_ros2._dynamic import serialize_dynamic

    from hexrotor_control.graph.bag import schema_text
    from hexrotor_control.graph.nodes.recorder_node import TF_TYPE, OdometryTf

    encode = serialize_dynamic(TF_TYPE, schema_text(TF_TYPE))[TF_TYPE]
    tf = OdometryTf()
    q = [0.1, 0.2, 0.3, math.sqrt(1 - 0.14)]
    for topic, child in (("/odometry", "base_link"), ("/uav1/odometry", "uav1/base_link"), ("/a/b/odometry", "a/b/base_link")):
        odo = odometry_msg(NS, [1.0, -2.0, 3.5], [0.1, 0.2, -0.3], q, [0.01, -0.02, 0.03])
        p = odo.pose.pose.position
        msg = {
            "transforms": [
                {
                    "header": {"stamp": {"sec": odo.header.stamp.sec, "nanosec": odo.header.stamp.nanosec}, "frame_id": "world"},
                    "child_frame_id": child,
                    "transform": {"translation": {"x": p.x, "y": p.y, "z": p.z}, "rotation": dict(zip("xyzw", q))},
                }
            ]
        }
        assert tf(topic, serialize_message(odo)) == encode(msg), topic
