"""The floor: a bare rclpy ping-pong with the node graph's messages, and nothing else.

Four nodes stand in for sim, trajectory, position and attitude. Per tick they publish
and take the same topics, message types and counts as the real graph (odometry and
``/clock`` out, six attitude debug vectors and the motor command back, and on every fifth
tick the reference, the setpoint and the position debug vectors), with the same QoS, the
same message helpers (the per-tick messages sent, and odometry and the rotor command taken,
as CDR bytes, as the graph does), the same lockstep chain (a tick of the position loop waits for its
reference, the attitude loop for its setpoint) and ``use_sim_time`` subscriptions. There
is no plant, no control law and no checks: what it costs is what ROS costs for this graph,
so ``graph step rate / floor step rate`` is the share of the time the graph's own work
leaves to ROS. ``hexrotor-bench`` runs it next to the graph, in the same process layout.

Run one role per process (what the benchmark's multi-process layout does)::

    python -m hexrotor_control.tools.bench.transport_floor sim --ticks 2500 --stats /tmp/sim.json
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import QuaternionStamped, Vector3Stamped
from nav_msgs.msg import Odometry
from rclpy.context import Context
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import MultiDOFJointTrajectory

from hexrotor_control.graph.cdr import stamp_ns
from hexrotor_control.graph.lockstep import TickCache
from hexrotor_control.graph.messages import NS_PER_S, motor_bytes, odometry_bytes, setpoint_bytes, to_msg_time, trajectory_msg, vector_bytes
from hexrotor_control.graph.process import make_executor, spin_process
from hexrotor_control.graph.qos import BODY_FRAME, DIAGNOSTICS_TOPIC, WORLD_FRAME, qos, status_name
from hexrotor_control.graph.series import from_msg_time
from hexrotor_control.graph.timing import Histogram
from hexrotor_control.laws.types import AttitudeSetpoint, PositionReference

ROLES = ("sim", "trajectory", "position", "attitude")
POSITION_DEBUG = ("force", "sliding_surface", "disturbance_estimate")
ATTITUDE_DEBUG = ("torque", "euler", "setpoint", "sliding_surface", "k1", "k2")
_HOVER = [138.8] * 6


def _diagnostics(node: Node, ns: int) -> DiagnosticArray:
    st = DiagnosticStatus(level=DiagnosticStatus.OK, name=status_name(node.get_fully_qualified_name()), message="nominal", hardware_id="hexrotor")
    st.values = [KeyValue(key=k, value="0") for k in ("mode", "odometry age [s]", "setpoint age [s]", "lost by message faults", "received odometry")]
    arr = DiagnosticArray(status=[st])
    arr.header.stamp = to_msg_time(ns)
    return arr


class FloorNode(Node):
    """One stand-in node of the floor (see module docstring).

    Parameters
    ----------
    role : str
        ``sim``, ``trajectory``, ``position`` or ``attitude``.
    ticks : int
        Ticks the sim role runs for.
    attitude_rate, position_rate : float
        Tick rates, Hz (the graph's defaults).
    """

    def __init__(self, role: str, ticks: int = 2500, attitude_rate: float = 250.0, position_rate: float = 50.0, **kwargs) -> None:  # noqa: ANN003
        sim_time = [] if role == "sim" else [Parameter("use_sim_time", value=True)]
        super().__init__(f"floor_{role}", parameter_overrides=sim_time, **kwargs)
        self.role = role
        self.published: dict[str, int] = {}
        self.period_ns = round(NS_PER_S / attitude_rate)
        every = round(attitude_rate / position_rate)
        self.tick = TickCache(self.period_ns * (1 if role in ("sim", "attitude") else every))
        self.slow_ns = self.period_ns * every
        q = qos(True)
        self.pubs = {}
        self._names: dict[str, str] = {}  # topic -> fully qualified name (as the graph's stats say)
        self.inputs: dict[str, int] = {}  # input topic -> stamp of the newest message
        if role == "sim":
            self.ticks, self.k = ticks, 0
            self._pub("/clock", ClockMsg, q)
            self._pub("odometry", Odometry, q)
            self.create_subscription(JointState, "command/motor_speed", self._on_command, q, raw=True)  # as the graph's sim: bytes
            self.latency = Histogram()
            self.finished = False
            self.started = False
            self._t_pub = self._t_first = 0
            self.resends = 0
            self.wall_s = float("nan")
            self._start_timer = self.create_timer(0.01, self._start)
            self.create_timer(0.2, self._resend)
        else:
            self.create_subscription(Odometry, "odometry", self._on_odometry, q, raw=True)
        if role == "trajectory":
            self._pub("command/trajectory", MultiDOFJointTrajectory, q)
        elif role == "position":
            for k in POSITION_DEBUG:
                self._pub(f"debug/position/{k}", Vector3Stamped, q)
            self._pub("command/attitude", QuaternionStamped, q)
            self._pub("command/thrust", Vector3Stamped, q)
            self._sub("command/trajectory", MultiDOFJointTrajectory, q)
        elif role == "attitude":
            for k in ATTITUDE_DEBUG:
                self._pub(f"debug/attitude/{k}", Vector3Stamped, q)
            self._pub("command/motor_speed", JointState, q)
            self._sub("command/attitude", QuaternionStamped, q)
            self._sub("command/thrust", Vector3Stamped, q)
        self._pub(DIAGNOSTICS_TOPIC, DiagnosticArray, q)
        self.odometry_ns: int | None = None

    # ------------------------------------------------------------ plumbing
    def _pub(self, topic: str, kind: type, q) -> None:  # noqa: ANN001
        self.pubs[topic] = self.create_publisher(kind, topic, q)
        self.published[topic] = 0
        self._names[topic] = self.pubs[topic].topic_name

    def _sub(self, topic: str, kind: type, q) -> None:  # noqa: ANN001
        self.inputs[topic] = -1

        def cb(msg) -> None:  # noqa: ANN001
            self.inputs[topic] = from_msg_time(msg.header.stamp)
            self._try()

        self.create_subscription(kind, topic, cb, q)

    def _send(self, ns: int, out: list[tuple[str, object]]) -> None:
        if ns % NS_PER_S == 0:
            out.append((DIAGNOSTICS_TOPIC, _diagnostics(self, ns)))
        for topic, _ in out:
            self.published[topic] += 1
        self.tick.answer(ns, [(self.pubs[t], m) for t, m in out])

    def stats(self) -> dict:
        """Publication counts per topic and, for the sim, the tick timing."""
        out: dict = {"node": self.get_fully_qualified_name(), "published": {self._names[t]: n for t, n in self.published.items()}}
        if self.role == "sim":
            lat = self.latency.summary()
            out["timing"] = {"latency": lat, "ticks": self.k, "steady_ticks": max(self.k - 1, 0), "steady_s": self.wall_s, "resends": self.resends}
        return out

    # ----------------------------------------------------------------- sim
    def _send_tick(self) -> None:
        """``/clock`` and odometry of the current tick, counted as published (the graph's sim counts its re-sends too)."""
        ns = self.k * self.period_ns
        self._t_pub = time.perf_counter_ns()
        self.pubs["/clock"].publish(ClockMsg(clock=to_msg_time(ns)))
        self.pubs["odometry"].publish(odometry_bytes(ns, (0.0, 0.0, 1.0), (0.1, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0)))
        self.published["/clock"] += 1
        self.published["odometry"] += 1

    def _publish_tick(self) -> None:
        self._send_tick()
        ns = self.k * self.period_ns
        if ns % NS_PER_S == 0:
            self.pubs[DIAGNOSTICS_TOPIC].publish(_diagnostics(self, ns))
            self.published[DIAGNOSTICS_TOPIC] += 1

    def _start(self) -> None:
        if not self.started and self.pubs["odometry"].get_subscription_count() >= 3:
            self.started = True
            self._start_timer.cancel()  # as the graph's sim
            self._publish_tick()

    def _resend(self) -> None:
        """Start-up: a message sent before its reader matched is lost; send the tick again (answers are replayed)."""
        if self.started and not self.finished and time.perf_counter_ns() - self._t_pub > 0.2e9:
            self._send_tick()
            self.resends += 1

    def _on_command(self, data: bytes) -> None:
        if self.finished or stamp_ns(data) != self.k * self.period_ns:
            return
        now = time.perf_counter_ns()
        if self.k == 0:
            self._t_first = now  # start-up: not timed
        else:
            self.latency.add(now - self._t_pub)
        self.k += 1
        if self.k >= self.ticks:
            self.finished = True
            self.wall_s = (now - self._t_first) / 1e9
            return
        self._publish_tick()

    # -------------------------------------------------------- controllers
    def _on_odometry(self, data: bytes) -> None:
        ns = stamp_ns(data)
        if self.tick.due(ns):
            self.odometry_ns = ns
            self._try()

    def _try(self) -> None:
        ns = self.odometry_ns
        if ns is None or not self.tick.pending(ns):  # as the graph's nodes: a late input does not replay the last answer
            return
        needs_input = self.role == "position" or (self.role == "attitude" and ns % self.slow_ns == 0)
        if needs_input and any(stamp < ns for stamp in self.inputs.values()):
            return  # lockstep: this tick waits for its reference / setpoint
        if self.role == "trajectory":
            out = [("command/trajectory", trajectory_msg(ns, PositionReference()))]
        elif self.role == "position":
            q, th = setpoint_bytes(ns, AttitudeSetpoint(0.0, 0.0, 0.0, 19.6))
            out = [("command/attitude", q), ("command/thrust", th)]  # in the graph's order: the setpoint, then telemetry
            out += [(f"debug/position/{k}", vector_bytes(ns, WORLD_FRAME, (0.0, 0.0, 0.0))) for k in POSITION_DEBUG]
        else:
            out = [("command/motor_speed", motor_bytes(ns, _HOVER))]  # the command first, as the graph's
            out += [(f"debug/attitude/{k}", vector_bytes(ns, BODY_FRAME, (0.0, 0.0, 0.0))) for k in ATTITUDE_DEBUG]
        self._send(ns, out)


def run_in_process(context: Context, executor: str, ticks: int, timeout: float = 600.0) -> list[dict]:
    """The four floor nodes on one executor of ``context``; their stats once the sim is done."""
    ex = make_executor(executor, context)
    nodes = [FloorNode(role, ticks, context=context) for role in ROLES]
    for n in nodes:
        ex.add_node(n)
    end = time.monotonic() + timeout
    try:
        while not nodes[0].finished and time.monotonic() < end:
            ex.spin_once(timeout_sec=0.1)
        return [n.stats() for n in nodes]
    finally:
        ex.shutdown()
        for n in nodes:
            n.destroy_node()


def main(argv: list[str] | None = None) -> int:
    """One floor node in this process (``python -m hexrotor_control.tools.bench.transport_floor ROLE``)."""
    ap = argparse.ArgumentParser(prog="python -m hexrotor_control.tools.bench.transport_floor", description=__doc__.split("\n\n")[0])
    ap.add_argument("role", choices=ROLES)
    ap.add_argument("--ticks", type=int, default=2500)
    ap.add_argument("--stats", help="write publication counts and timing here (JSON) at the end")
    a, ros_args = ap.parse_known_args(argv)
    rclpy.init(args=[sys.argv[0], *ros_args])
    node = FloorNode(a.role, a.ticks)
    try:
        spin_process(node, lambda: a.role == "sim" and node.finished)  # as a node process of the graph spins
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if a.stats:
            with open(a.stats, "w", encoding="utf-8") as f:
                json.dump(node.stats(), f)
        node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
