"""Messages -> arrays, and a run's time series from its messages. No ROS import.

These functions only read fields, so they work on rclpy message objects and on messages
decoded from an MCAP bag by ``mcap-ros2-support`` alike; the fixed-layout samples are also
read straight from their CDR bytes (:func:`sample_values`), to the same doubles.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from typing import Any

import numpy as np

from hexrotor_control.graph import cdr
from hexrotor_control.laws.types import AttitudeSetpoint, PositionReference
from hexrotor_sim.plant.rotation import quat_to_euler, rotate

NS_PER_S = 1_000_000_000

#: Relative topic names a run's series is built from (the monitor subscribes to these, the
#: analysis reads them from bags), with their message types as ``pkg/msg/Type``.
SERIES_TOPICS: dict[str, str] = {
    "odometry": "nav_msgs/msg/Odometry",
    "command/trajectory": "trajectory_msgs/msg/MultiDOFJointTrajectory",
    "command/attitude": "geometry_msgs/msg/QuaternionStamped",
    "command/thrust": "geometry_msgs/msg/Vector3Stamped",
    "command/motor_speed": "sensor_msgs/msg/JointState",
    **{f"debug/position/{k}": "geometry_msgs/msg/Vector3Stamped" for k in ("sliding_surface", "disturbance_estimate", "force")},
    **{f"debug/attitude/{k}": "geometry_msgs/msg/Vector3Stamped" for k in ("sliding_surface", "k1", "k2", "torque", "euler", "setpoint")},
}


def from_msg_time(t: Any) -> int:
    """builtin_interfaces/Time -> integer nanoseconds."""
    return t.sec * NS_PER_S + t.nanosec


def odometry_values(m: Any) -> tuple[float, ...]:
    """An Odometry message as 13 plain values: position, quaternion (x, y, z, w), body velocity, body rates.

    The nodes keep odometry samples in this form (:func:`hexrotor_control.graph.cdr.read_odometry_values`
    reads it straight from a sample's bytes).
    """
    pp, oo = m.pose.pose.position, m.pose.pose.orientation
    lin, ang = m.twist.twist.linear, m.twist.twist.angular
    return (pp.x, pp.y, pp.z, oo.x, oo.y, oo.z, oo.w, lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)


def attitude_value_arrays(v: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    """ZYX Euler angles and body rates from :func:`odometry_values` (what the attitude loop takes every tick)."""
    return np.array(quat_to_euler(v[3], v[4], v[5], v[6])), np.array(v[10:13])


def odometry_value_arrays(v: Sequence[float]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Position, velocity (world), ZYX Euler angles and body rates from :func:`odometry_values`."""
    eta, w = attitude_value_arrays(v)
    return np.array(v[0:3]), np.array(rotate((v[3], v[4], v[5], v[6]), (v[7], v[8], v[9]))), eta, w


def odometry_arrays(m: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Position, velocity (world), ZYX Euler angles and body rates from an Odometry message."""
    return odometry_value_arrays(odometry_values(m))


def trajectory_reference(m: Any) -> PositionReference:
    """PositionReference from the first point of a MultiDOFJointTrajectory."""
    pt = m.points[0]
    tf = pt.transforms[0]
    tr, ro = tf.translation, tf.rotation
    yaw = quat_to_euler(ro.x, ro.y, ro.z, ro.w)[2]
    vel = pt.velocities[0] if pt.velocities else None
    acc = pt.accelerations[0] if pt.accelerations else None
    v = np.array([vel.linear.x, vel.linear.y, vel.linear.z]) if vel else np.zeros(3)
    a = np.array([acc.linear.x, acc.linear.y, acc.linear.z]) if acc else np.zeros(3)
    return PositionReference(np.array([tr.x, tr.y, tr.z]), v, a, yaw, vel.angular.z if vel else 0.0)


def setpoint_from_msgs(q: Any, t: Any) -> AttitudeSetpoint:
    """AttitudeSetpoint from the two setpoint messages."""
    qq = q.quaternion
    r, p, y = quat_to_euler(qq.x, qq.y, qq.z, qq.w)
    return AttitudeSetpoint(r, p, y, t.vector.z)


def vector_array(m: Any) -> np.ndarray:
    """Vector3Stamped -> array."""
    return np.array([m.vector.x, m.vector.y, m.vector.z])


def message_values(topic: str, m: Any) -> Any:
    """The values a run's series takes from one message of a :data:`SERIES_TOPICS` topic (a message object's fields).

    Odometry: :func:`odometry_values`; the trajectory: its :class:`PositionReference`; the rotor
    command: its speeds; a quaternion setpoint: (x, y, z, w); a vector: (x, y, z).
    """
    kind = SERIES_TOPICS[topic]
    if kind == "nav_msgs/msg/Odometry":
        return odometry_values(m)
    if kind == "trajectory_msgs/msg/MultiDOFJointTrajectory":
        return trajectory_reference(m)
    if kind == "sensor_msgs/msg/JointState":
        return tuple(m.velocity)
    if kind == "geometry_msgs/msg/QuaternionStamped":
        q = m.quaternion
        return (q.x, q.y, q.z, q.w)
    v = m.vector
    return (v.x, v.y, v.z)


#: Topics whose samples have a fixed layout :func:`sample_values` reads from their bytes (all but the trajectory)
BYTES_TOPICS = tuple(t for t, kind in SERIES_TOPICS.items() if kind != "trajectory_msgs/msg/MultiDOFJointTrajectory")


def sample_values(topic: str, data: bytes) -> tuple[int, Any]:
    """Stamp (ns) and :func:`message_values` of one sample's CDR bytes (a :data:`BYTES_TOPICS` topic), read with :mod:`~hexrotor_control.graph.cdr`.

    The same doubles as the message object's fields (a few microseconds instead of a message
    object built and read): what the monitor keeps and what a bag is read with.
    """
    kind = SERIES_TOPICS[topic]
    if kind == "nav_msgs/msg/Odometry":
        ns, _, _, values = cdr.read_odometry_values(data)
        return ns, values
    if kind == "sensor_msgs/msg/JointState":
        ns, velocity = cdr.read_joint_velocity(data)
        return ns, tuple(velocity)
    if kind == "geometry_msgs/msg/QuaternionStamped":
        return cdr.read_stamped_doubles(data, 4)
    if kind == "geometry_msgs/msg/Vector3Stamped":
        return cdr.read_stamped_doubles(data, 3)
    raise ValueError(f"{topic} ({kind}) has no fixed layout to read from bytes")


def build_series(by_stamp: dict[str, dict[int, object]]) -> dict[str, np.ndarray]:
    """Time series in the runner's layout from messages (objects) keyed by topic and stamp: :func:`series_from_values` of their :func:`message_values`.

    Works on rclpy messages and on messages decoded from an MCAP bag (same field names).
    """
    return series_from_values({t: {s: message_values(t, m) for s, m in d.items()} for t, d in by_stamp.items() if t in SERIES_TOPICS})


def series_from_values(by_stamp: dict[str, dict[int, Any]]) -> dict[str, np.ndarray]:
    """Time series in the runner's layout from each message's :func:`message_values`, keyed by topic and stamp.

    One row per attitude tick (motor command with odometry of the same stamp); reference,
    setpoint and position-law output are held from the latest position tick, as in the
    runner, so :func:`hexrotor_sim.metrics.score` scores a graph run and a runner run alike.
    The values come from message objects (:func:`build_series`) or from the samples' bytes
    (:func:`sample_values`): the same doubles either way.
    """
    by_stamp = defaultdict(dict, by_stamp)
    motor = by_stamp["command/motor_speed"]
    odo = by_stamp["odometry"]
    stamps = sorted(s for s in motor if s in odo)
    n = len(stamps)
    z = lambda *shape: np.full((n, *shape), np.nan)  # noqa: E731
    d = {
        k: z(3)
        for k in (
            "position",
            "velocity",
            "euler",
            "angular_velocity",
            "ref_position",
            "ref_velocity",
            "pos_error",
            "force",
            "setpoint",
            "att_error",
            "torque",
            "att_surface",
            "pos_surface",
            "disturbance_estimate",
        )
    }
    d["t"], d["quaternion"], d["thrust"], d["rotor_cmd"] = z(), z(4), z(), z(6)
    have_k = bool(by_stamp["debug/attitude/k1"])
    if have_k:
        d["k1"], d["k2"] = z(3), z(3)
    held = {"ref": None, "att": None, "thrust": None, "force": None, "S": None, "dhat": None}
    traj, att, thr = by_stamp["command/trajectory"], by_stamp["command/attitude"], by_stamp["command/thrust"]
    dbg = by_stamp
    for i, s in enumerate(stamps):
        if s in traj:
            held["ref"] = traj[s]
        if s in att and s in thr:
            r, p_, y = quat_to_euler(*att[s])
            held["att"] = AttitudeSetpoint(r, p_, y, thr[s][2])
        if s in dbg["debug/position/force"]:
            held["force"] = np.array(dbg["debug/position/force"][s])
        if s in dbg["debug/position/sliding_surface"] and s in dbg["debug/position/disturbance_estimate"]:
            held["S"] = np.array(dbg["debug/position/sliding_surface"][s])
            held["dhat"] = np.array(dbg["debug/position/disturbance_estimate"][s])
        m = odo[s]
        p, v, _, w = odometry_value_arrays(m)
        q = np.array(m[3:7])
        eta = np.array(quat_to_euler(*q))
        d["t"][i] = s / NS_PER_S
        d["position"][i], d["velocity"][i], d["quaternion"][i], d["euler"][i], d["angular_velocity"][i] = p, v, q, eta, w
        sp = held["att"]
        if sp is not None:
            d["setpoint"][i] = (sp.roll, sp.pitch, sp.yaw)
            d["thrust"][i] = sp.thrust
            d["att_error"][i] = (eta - d["setpoint"][i] + np.pi) % (2 * np.pi) - np.pi
        ref = held["ref"]
        if ref is not None:
            d["ref_position"][i], d["ref_velocity"][i] = ref.position, ref.velocity
            d["pos_error"][i] = p - ref.position
        d["force"][i] = held["force"] if held["force"] is not None else 0.0
        if held["S"] is not None:
            d["pos_surface"][i], d["disturbance_estimate"][i] = held["S"], held["dhat"]
        d["rotor_cmd"][i] = motor[s]
        if s in dbg["debug/attitude/torque"]:
            d["torque"][i] = dbg["debug/attitude/torque"][s]
        if s in dbg["debug/attitude/sliding_surface"]:
            d["att_surface"][i] = dbg["debug/attitude/sliding_surface"][s]
        if have_k and s in dbg["debug/attitude/k1"] and s in dbg["debug/attitude/k2"]:
            d["k1"][i], d["k2"][i] = dbg["debug/attitude/k1"][s], dbg["debug/attitude/k2"][s]
    return d
