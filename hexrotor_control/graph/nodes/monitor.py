"""monitor: listens to a vehicle's topics and rebuilds the run's time series from the stamps.

Used by the bringup to print the metrics table, and by the tests to compare the node graph
with the ROS-free runner. The series has the runner's layout and semantics: one row per
attitude tick, reference, setpoint and position-law output held from the latest position
tick, so :func:`hexrotor_sim.metrics.score` scores both the same way. Every subscription is
reliable with ``KEEP_ALL`` history: nothing is dropped, and message counts are kept per topic.

It only copies numbers: the per-tick samples are taken as bytes (``raw=True``) and read with
:func:`~hexrotor_control.graph.series.sample_values` (a few microseconds; an rclpy message
object costs tens), the trajectory as a message; ``/clock`` and the path are only counted.
"""

from __future__ import annotations

from collections import defaultdict

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import Header

from hexrotor_control.graph.admission import Gate, GuardedSubscription
from hexrotor_control.graph.cdr import DecodeError
from hexrotor_control.graph.messages import message_class
from hexrotor_control.graph.qos import DIAGNOSTICS_TOPIC, LATCHED_QOS, READY_TOPIC, publishers_of, status_namespace
from hexrotor_control.graph.series import BYTES_TOPICS, SERIES_TOPICS, from_msg_time, message_values, sample_values, series_from_values

RECORD_QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_ALL)


TOPICS: dict[str, type] = {topic: message_class(kind) for topic, kind in SERIES_TOPICS.items()}
#: what the attitude node publishes per tick besides the command (the laws' internals only where a law has them)
ATTITUDE_TICK_TOPICS = [t for t in TOPICS if t.startswith("debug/attitude/")]


def expected_topics(attitude_only: bool) -> list[str]:
    """Topics that have a publisher in a graph (no position node in an attitude-only scenario)."""
    series = [t for t in TOPICS if not (attitude_only and (t.startswith("debug/position/") or t == "command/trajectory"))]
    return [*series, DIAGNOSTICS_TOPIC]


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
        #: :func:`~hexrotor_control.graph.series.message_values` of every series message heard, by topic and stamp
        self.by_stamp: dict[str, dict[int, object]] = defaultdict(dict)
        self.counts: dict[str, int] = defaultdict(int)
        self.undecodable: dict[str, int] = defaultdict(int)
        # the graph's own publishers only (an intruder's sample stamped like a tick would take its row)
        self.gate = Gate(self)
        for topic in TOPICS:
            self.gate.guard(topic, publishers_of(topic))
        self.subs = {t: GuardedSubscription(self, kind, t, RECORD_QOS, self._make(t), self.gate, t in BYTES_TOPICS) for t, kind in TOPICS.items()}
        self.create_timer(0.2, self.gate.refresh, clock=Clock(clock_type=ClockType.STEADY_TIME))
        # an observer hears every topic of the graph (the lockstep start relies on it), so the
        # monitor also takes /clock and the latched reference path, counting them only
        for topic, kind, q in (
            ("/clock", message_class("rosgraph_msgs/msg/Clock"), RECORD_QOS),
            ("reference_path", message_class("nav_msgs/msg/Path"), LATCHED_QOS),
        ):
            self.create_subscription(kind, topic, self._counter(topic), q, raw=True)
        #: (status name, stamp ns, mode, level) of every status of this vehicle's nodes heard, in arrival order
        self.modes: list[tuple[str, int, str, bytes]] = []
        self._namespace = self.get_namespace().strip("/")
        self.subs[DIAGNOSTICS_TOPIC] = self.create_subscription(DiagnosticArray, DIAGNOSTICS_TOPIC, self._on_diagnostics, RECORD_QOS)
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

    def _on_diagnostics(self, msg) -> None:  # noqa: ANN001
        own = [st for st in msg.status if status_namespace(st.name) == self._namespace]  # /diagnostics carries every vehicle's
        if not own:
            return
        self.counts[DIAGNOSTICS_TOPIC] += 1
        for st in own:
            self.modes.append((st.name, from_msg_time(msg.header.stamp), st.message, st.level))

    def failsafes(self) -> dict[str, tuple[int, str]]:
        """First failsafe each node reported (a status above OK): node -> (stamp ns, mode)."""
        out: dict[str, tuple[int, str]] = {}
        for name, ns, mode, level in self.modes:
            if level != DiagnosticStatus.OK and name not in out:
                out[name] = (ns, mode)
        return out

    def _make(self, topic: str):  # noqa: ANN202
        counts, kept = self.counts, self.by_stamp[topic]
        if topic in BYTES_TOPICS:

            def cb(data: bytes) -> None:
                counts[topic] += 1
                try:
                    ns, values = sample_values(topic, data)
                except DecodeError:
                    self.undecodable[topic] += 1  # (not a sample of ours: a big-endian publisher)
                    return
                if ns not in kept:  # re-sends keep the first
                    kept[ns] = values

            return cb

        def cb_msg(msg) -> None:  # noqa: ANN001
            counts[topic] += 1
            kept.setdefault(from_msg_time(msg.header.stamp), message_values(topic, msg))

        return cb_msg

    def _counter(self, topic: str):  # noqa: ANN202
        def cb(msg) -> None:  # noqa: ANN001
            self.counts[topic] += 1

        return cb

    def ticks(self) -> int:
        """Attitude ticks heard whole so far: stamps of a motor command and of every attitude topic heard in the run.

        The attitude node sends a tick's command first (the sim waits for it) and its
        telemetry after, so a command alone does not yet make a complete row.
        """
        motor = self.by_stamp.get("command/motor_speed")
        if not motor:
            return 0
        rest = [d for t in ATTITUDE_TICK_TOPICS if (d := self.by_stamp.get(t))]
        return len(motor.keys() & set.intersection(*(set(d) for d in rest))) if rest else len(motor)

    def series(self) -> dict[str, np.ndarray]:
        """Time series in the runner's layout (see :func:`hexrotor_control.graph.series.series_from_values`)."""
        return series_from_values(self.by_stamp)
