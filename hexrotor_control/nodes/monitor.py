"""monitor: listens to a vehicle's topics and rebuilds the run's time series from the stamps.

Used by the bringup to print the metrics table, and by the tests to compare the node graph
with the ROS-free runner. The series has the runner's layout and semantics: one row per
attitude tick, reference, setpoint and position-law output held from the latest position
tick, so :func:`hexrotor_sim.metrics.score` scores both the same way. Every subscription is
reliable with ``KEEP_ALL`` history: nothing is dropped, and message counts are kept per topic.
"""

from __future__ import annotations

from collections import defaultdict

import numpy as np
from geometry_msgs.msg import QuaternionStamped, Vector3Stamped
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState
from std_msgs.msg import Header
from trajectory_msgs.msg import MultiDOFJointTrajectory

from hexrotor_sim.rotation import quat_to_euler

from .common import LATCHED_QOS, NS_PER_S, READY_TOPIC, from_msg_time, odometry_arrays, setpoint_from_msgs, trajectory_reference, vector_array

RECORD_QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_ALL)

TOPICS: dict[str, type] = {
    "odometry": Odometry,
    "command/trajectory": MultiDOFJointTrajectory,
    "command/attitude": QuaternionStamped,
    "command/thrust": Vector3Stamped,
    "command/motor_speed": JointState,
    "debug/position/sliding_surface": Vector3Stamped,
    "debug/position/disturbance_estimate": Vector3Stamped,
    "debug/position/force": Vector3Stamped,
    "debug/attitude/sliding_surface": Vector3Stamped,
    "debug/attitude/k1": Vector3Stamped,
    "debug/attitude/k2": Vector3Stamped,
    "debug/attitude/torque": Vector3Stamped,
}


def expected_topics(attitude_only: bool) -> list[str]:
    """Topics that have a publisher in a graph (no position node in an attitude-only scenario)."""
    return [t for t in TOPICS if not (attitude_only and (t.startswith("debug/position/") or t == "command/trajectory"))]


class Monitor(Node):
    """Collect every message of one vehicle's graph, keyed by stamp.

    Parameters
    ----------
    expect : list of str, optional
        Topics whose publishers must have matched this node's subscriptions before it
        announces itself ready on ``recorder/ready`` (the lockstep sim waits for that, so
        not even tick 0 can be missed).
    """

    def __init__(self, expect: list[str] | None = None, **kwargs) -> None:  # noqa: ANN003
        super().__init__("monitor", **kwargs)
        self.by_stamp: dict[str, dict[int, object]] = defaultdict(dict)
        self.counts: dict[str, int] = defaultdict(int)
        self.subs = {topic: self.create_subscription(kind, topic, self._make(topic), RECORD_QOS) for topic, kind in TOPICS.items()}
        self.ready = False
        self._expect = list(expect or [])
        self._ready_pub = self.create_publisher(Header, READY_TOPIC, LATCHED_QOS)
        self._ready_timer = self.create_timer(0.02, self._check_ready, clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _check_ready(self) -> None:
        if self.ready or not all(self.subs[t].get_publisher_count() >= 1 for t in self._expect):
            return
        self.ready = True
        msg = Header(frame_id=self.get_fully_qualified_name())
        msg.stamp = self.get_clock().now().to_msg()
        self._ready_pub.publish(msg)
        self._ready_timer.cancel()

    def _make(self, topic: str):  # noqa: ANN202
        def cb(msg) -> None:  # noqa: ANN001
            self.counts[topic] += 1
            self.by_stamp[topic].setdefault(from_msg_time(msg.header.stamp), msg)  # re-sends keep the first

        return cb

    def ticks(self) -> int:
        """Attitude ticks answered so far (motor commands with distinct stamps)."""
        return len(self.by_stamp["command/motor_speed"])

    def series(self) -> dict[str, np.ndarray]:
        """Time series in the runner's layout (see module docstring)."""
        motor = self.by_stamp["command/motor_speed"]
        odo = self.by_stamp["odometry"]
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
        have_k = bool(self.by_stamp["debug/attitude/k1"])
        if have_k:
            d["k1"], d["k2"] = z(3), z(3)
        held = {"ref": None, "att": None, "thrust": None, "force": None, "S": None, "dhat": None}
        traj, att, thr = self.by_stamp["command/trajectory"], self.by_stamp["command/attitude"], self.by_stamp["command/thrust"]
        dbg = self.by_stamp
        for i, s in enumerate(stamps):
            if s in traj:
                held["ref"] = trajectory_reference(traj[s])
            if s in att and s in thr:
                held["att"] = setpoint_from_msgs(att[s], thr[s])
            if s in dbg["debug/position/force"]:
                held["force"] = vector_array(dbg["debug/position/force"][s])
                held["S"] = vector_array(dbg["debug/position/sliding_surface"][s])
                held["dhat"] = vector_array(dbg["debug/position/disturbance_estimate"][s])
            m = odo[s]
            p, v, _, w = odometry_arrays(m)
            o = m.pose.pose.orientation
            q = np.array([o.x, o.y, o.z, o.w])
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
            d["rotor_cmd"][i] = motor[s].velocity
            if s in dbg["debug/attitude/torque"]:
                d["torque"][i] = vector_array(dbg["debug/attitude/torque"][s])
            if s in dbg["debug/attitude/sliding_surface"]:
                d["att_surface"][i] = vector_array(dbg["debug/attitude/sliding_surface"][s])
            if have_k and s in dbg["debug/attitude/k1"]:
                d["k1"][i], d["k2"][i] = vector_array(dbg["debug/attitude/k1"][s]), vector_array(dbg["debug/attitude/k2"][s])
        return d
