"""Message factories and conversions: the per-tick messages as CDR bytes (and as rclpy messages), message classes by name.

Nothing here computes control; it turns arrays into messages.
"""

from __future__ import annotations

import functools
import importlib
from collections.abc import Sequence

from builtin_interfaces.msg import Time
from geometry_msgs.msg import QuaternionStamped, Vector3Stamped
from nav_msgs.msg import Odometry
from rclpy.serialization import deserialize_message
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import MultiDOFJointTrajectory, MultiDOFJointTrajectoryPoint

from hexrotor_control.graph import cdr
from hexrotor_control.graph.qos import BODY_FRAME, ROTOR_NAMES, WORLD_FRAME
from hexrotor_control.laws.types import AttitudeSetpoint, PositionReference
from hexrotor_sim.plant.rotation import euler_to_quat, rotate

NS_PER_S = 1_000_000_000


def message_class(type_name: str) -> type:
    """Python class of a message type ``pkg/msg/Type``."""
    pkg, _, name = type_name.split("/")
    return getattr(importlib.import_module(f"{pkg}.msg"), name)


# ------------------------------------------------------------------------ time
def to_msg_time(ns: int) -> Time:
    """Integer nanoseconds -> builtin_interfaces/Time."""
    return Time(sec=ns // NS_PER_S, nanosec=ns % NS_PER_S)


# -------------------------------------------------------------------- messages
# The per-tick messages are published as CDR bytes (hexrotor_control.graph.cdr: a fraction of the
# cost of rclpy's message objects); each ``*_msg`` helper is the same sample as an rclpy
# message, read back from those bytes (tests, tools), so the encoding is written once.
ODOMETRY_WRITER = cdr.OdometryWriter(WORLD_FRAME, BODY_FRAME)
MOTOR_WRITER = cdr.JointStateWriter(BODY_FRAME, ROTOR_NAMES)
ATTITUDE_WRITER = cdr.QuaternionStampedWriter(WORLD_FRAME)


@functools.cache
def vector_writer(frame: str) -> cdr.Vector3StampedWriter:
    """The Vector3Stamped writer of a frame (one per frame, shared)."""
    return cdr.Vector3StampedWriter(frame)


def odometry_bytes(ns: int, p: Sequence[float], v_world: Sequence[float], q: Sequence[float], w_body: Sequence[float]) -> bytes:
    """nav_msgs/Odometry (CDR): pose in ``world``, twist in ``base_link`` (REP 103/105 convention)."""
    x, y, z, w = map(float, q)
    vb = rotate((-x, -y, -z, w), tuple(map(float, v_world)))
    return ODOMETRY_WRITER.pack(ns, p, (x, y, z, w), vb, w_body)


def odometry_msg(ns: int, p: Sequence[float], v_world: Sequence[float], q: Sequence[float], w_body: Sequence[float]) -> Odometry:
    """:func:`odometry_bytes` as an rclpy message."""
    return deserialize_message(odometry_bytes(ns, p, v_world, q, w_body), Odometry)


def setpoint_bytes(ns: int, sp: AttitudeSetpoint) -> tuple[bytes, bytes]:
    """Attitude setpoint as QuaternionStamped (world) and collective thrust as Vector3Stamped (base_link z, N), CDR."""
    return ATTITUDE_WRITER.pack(ns, euler_to_quat(sp.roll, sp.pitch, sp.yaw)), vector_writer(BODY_FRAME).pack(ns, (0.0, 0.0, float(sp.thrust)))


def setpoint_msgs(ns: int, sp: AttitudeSetpoint) -> tuple[QuaternionStamped, Vector3Stamped]:
    """:func:`setpoint_bytes` as rclpy messages."""
    q, t = setpoint_bytes(ns, sp)
    return deserialize_message(q, QuaternionStamped), deserialize_message(t, Vector3Stamped)


def motor_bytes(ns: int, speeds: Sequence[float]) -> bytes:
    """sensor_msgs/JointState (CDR) with the six rotor speeds (rad/s) in ``velocity``."""
    return MOTOR_WRITER.pack(ns, speeds)


def motor_msg(ns: int, speeds: Sequence[float]) -> JointState:
    """:func:`motor_bytes` as an rclpy message."""
    return deserialize_message(motor_bytes(ns, speeds), JointState)


def vector_bytes(ns: int, frame: str, v: Sequence[float]) -> bytes:
    """geometry_msgs/Vector3Stamped (CDR; debug quantities)."""
    return vector_writer(frame).pack(ns, v)


def vector_msg(ns: int, frame: str, v: Sequence[float]) -> Vector3Stamped:
    """:func:`vector_bytes` as an rclpy message."""
    return deserialize_message(vector_bytes(ns, frame, v), Vector3Stamped)


def trajectory_msg(ns: int, ref: PositionReference) -> MultiDOFJointTrajectory:
    """One-point MultiDOFJointTrajectory: pose, velocity (yaw rate as angular z), acceleration."""
    m = MultiDOFJointTrajectory()
    m.header.stamp = to_msg_time(ns)
    m.header.frame_id = WORLD_FRAME
    m.joint_names = [BODY_FRAME]
    pt = MultiDOFJointTrajectoryPoint()
    from geometry_msgs.msg import Transform, Twist

    tf = Transform()
    tf.translation.x, tf.translation.y, tf.translation.z = (float(c) for c in ref.position)
    tf.rotation.x, tf.rotation.y, tf.rotation.z, tf.rotation.w = euler_to_quat(0.0, 0.0, ref.yaw)
    vel, acc = Twist(), Twist()
    vel.linear.x, vel.linear.y, vel.linear.z = (float(c) for c in ref.velocity)
    vel.angular.z = float(ref.yaw_rate)
    acc.linear.x, acc.linear.y, acc.linear.z = (float(c) for c in ref.acceleration)
    pt.transforms, pt.velocities, pt.accelerations = [tf], [vel], [acc]
    m.points = [pt]
    return m
