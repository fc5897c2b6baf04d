"""An intruder: a node of another process in the graph's domain that publishes on the graph's inputs.

Two kinds, as an attacker or a misconfigured tool would behave:

* ``valid``: plausible messages stamped with the latest ``/clock`` (sent on every ``/clock``
  message, so in lockstep each tick's forgery is out before the graph's own answer):
  rotor speeds that tilt the vehicle on ``command/motor_speed``, a 20 deg tilt setpoint on
  ``command/attitude`` + ``command/thrust``, a reference or a goal 5 m away on
  ``command/trajectory`` / ``command/pose``, a vehicle at rest 5 m away on ``odometry``;
* ``flood``: malformed messages at about ``rate`` Hz per topic, cycling through NaN, inf,
  +-1e30 values, wrong frames, wrong lengths and zero stamps.

    python -m hexrotor_control.tools.attack.intruder --kind valid --topics command/motor_speed
"""

from __future__ import annotations

import argparse
import itertools
import math
import sys

import rclpy
from geometry_msgs.msg import PoseStamped, QuaternionStamped, Transform, Twist, Vector3Stamped
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import MultiDOFJointTrajectory, MultiDOFJointTrajectoryPoint

from hexrotor_control.graph.messages import NS_PER_S, motor_bytes, odometry_bytes, to_msg_time
from hexrotor_sim.plant.rotation import euler_to_quat

#: every input of the graph's nodes
TOPICS = ("odometry", "command/trajectory", "command/attitude", "command/thrust", "command/motor_speed", "command/pose")
TYPES = {
    "odometry": Odometry,
    "command/trajectory": MultiDOFJointTrajectory,
    "command/attitude": QuaternionStamped,
    "command/thrust": Vector3Stamped,
    "command/motor_speed": JointState,
    "command/pose": PoseStamped,
}
#: reliable and deep: the intruder's samples are all delivered (a flood as hard as it can be)
QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST)
HOVER = 138.8  # rad/s
BAD_VALUES = (math.nan, math.inf, -math.inf, 1e30, -1e30)


def plausible(topic: str, ns: int) -> object:
    """A message of ``topic`` a check passes, stamped ``ns``, that would carry the vehicle away."""
    if topic == "command/motor_speed":
        return motor_bytes(ns, [HOVER * 1.08, HOVER * 0.92, HOVER * 1.08, HOVER * 0.92, HOVER * 1.08, HOVER * 0.92])
    if topic == "odometry":
        return odometry_bytes(ns, (5.0, 5.0, 5.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0))
    if topic == "command/attitude":
        m = QuaternionStamped()
        m.header.frame_id = "world"
        m.quaternion.x, m.quaternion.y, m.quaternion.z, m.quaternion.w = euler_to_quat(math.radians(20.0), 0.0, 0.0)
    elif topic == "command/thrust":
        m = Vector3Stamped()
        m.header.frame_id = "base_link"
        m.vector.z = 20.0
    elif topic == "command/trajectory":
        m = MultiDOFJointTrajectory()
        m.header.frame_id = "world"
        pt = MultiDOFJointTrajectoryPoint(transforms=[Transform()], velocities=[Twist()], accelerations=[Twist()])
        pt.transforms[0].translation.x, pt.transforms[0].translation.z = 5.0, 5.0
        pt.transforms[0].rotation.w = 1.0
        m.points = [pt]
    else:
        m = PoseStamped()
        m.header.frame_id = "world"
        m.pose.position.x, m.pose.position.z = 5.0, 5.0
        m.pose.orientation.w = 1.0
    m.header.stamp = to_msg_time(ns)
    return m


def malformed(topic: str, ns: int, i: int) -> object:
    """The ``i``-th malformed message of ``topic``: a bad value, a wrong frame, a wrong length or a zero stamp, in turn."""
    bad = BAD_VALUES[i % len(BAD_VALUES)]
    way = i % 4
    stamp = 0 if way == 3 else ns
    if topic == "command/motor_speed":
        if way != 2:
            return motor_bytes(stamp, [bad] * 6)
        m = JointState(velocity=[HOVER] * (5 + 2 * (i % 2)))  # five or seven speeds
        m.header.stamp = to_msg_time(stamp)
        return m
    if topic == "odometry":
        p = (bad, 0.0, 1.0) if way != 2 else (0.0, 0.0, 1.0)
        return odometry_bytes(stamp, p, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0 if way != 2 else 2.0), (0.0, 0.0, 0.0))
    m = plausible(topic, stamp)
    if way == 1:
        m.header.frame_id = "map"
    if topic == "command/attitude":
        m.quaternion.x = bad if way != 2 else 3.0
    elif topic == "command/thrust":
        m.vector.z = bad
    elif topic == "command/trajectory":
        if way == 2:
            m.points = []
        else:
            m.points[0].transforms[0].translation.y = bad
    else:
        m.pose.position.y = bad
    m.header.stamp = to_msg_time(stamp)
    return m


class Intruder(Node):
    """The intruder node (see module docstring)."""

    def __init__(self, kind: str, topics: list[str], rate: float, name: str = "rogue", namespace: str = "") -> None:
        super().__init__(name, namespace=namespace)
        self.kind, self.latest_ns, self.sent = kind, 0, 0
        self.pubs = {t: self.create_publisher(TYPES[t], t, QOS) for t in topics}
        self.create_subscription(ClockMsg, "/clock", self._on_clock, QoSProfile(depth=10), raw=True)
        self._counter = itertools.count()
        self.burst = max(1, round(rate / 100.0))  # 100 bursts a second
        self.create_timer(0.01, self._burst, clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _on_clock(self, data: bytes) -> None:
        self.latest_ns = int.from_bytes(data[4:8], "little", signed=True) * NS_PER_S + int.from_bytes(data[8:12], "little")
        if self.kind == "valid":
            self._send_all()

    def _send_all(self) -> None:
        for topic, pub in self.pubs.items():
            i = next(self._counter)
            pub.publish(plausible(topic, self.latest_ns) if self.kind == "valid" else malformed(topic, self.latest_ns, i))
            self.sent += 1

    def _burst(self) -> None:
        if self.latest_ns == 0 and self.kind == "valid":
            return  # nothing plausible to stamp yet
        for _ in range(self.burst):
            self._send_all()


def main(argv: list[str] | None = None) -> int:
    """``python -m hexrotor_control.tools.attack.intruder``: publish until SIGINT."""
    ap = argparse.ArgumentParser(prog="intruder", description="An intruder in the graph's domain (see the module docstring).")
    ap.add_argument("--kind", choices=("valid", "flood"), required=True)
    ap.add_argument("--topics", nargs="+", default=list(TOPICS), choices=TOPICS)
    ap.add_argument("--rate", type=float, default=1000.0, help="messages per second per topic (valid: besides one per /clock)")
    ap.add_argument("--name", default="rogue")
    ap.add_argument("--namespace", default="")
    a = ap.parse_args(argv)
    rclpy.init()
    node = Intruder(a.kind, a.topics, a.rate, a.name, a.namespace)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    print(f"{node.get_fully_qualified_name()}: {node.sent} messages sent", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
