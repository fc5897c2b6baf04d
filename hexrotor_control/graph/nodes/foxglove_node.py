"""foxglove_node: every graph topic, live, over the Foxglove WebSocket protocol (foxglove-sdk).

    ros2 run hexrotor_control foxglove_node --ros-args -p port:=8765
    hexrotor-bringup --scenario helix --real-time --foxglove        # the same, started with the graph

Open ``ws://localhost:8765`` in Foxglove (*Open connection* -> *Foxglove WebSocket*), then
*Layout -> Import from file* -> ``docs/foxglove_layout.json``: the layout of the bags works
on the live connection, because the channels are what a bag holds:

* one channel per topic, discovered as the recorder discovers them (``include_regex``,
  ``exclude_regex``), with the ``ros2msg`` schema the bag stores
  (:func:`hexrotor_control.graph.bag.schema_text`) and the publishers' ``cdr`` bytes unchanged
  (raw subscriptions);
* ``/tf`` (``world`` -> ``base_link``) made from each odometry sample, as the recorder does
  (:class:`hexrotor_control.graph.nodes.recorder_node.OdometryTf`);
* every message's log time is its header stamp, i.e. sim time (a message without a header:
  the latest stamp seen), and the server's time (Foxglove's clock) follows ``/clock``;
* a latched topic's last message (``reference_path``) is sent again to a client that
  subscribes later, as a transient-local topic is in ROS.

It is a viewer, never part of the flight: not an observer the sim waits for (the writers
wait for its reader to match, so that it cannot stand in for an observer: ``viewers``), its
subscriptions are best effort (latched topics excepted, to get ``reference_path``), so a
slow viewer or a stalled browser cannot slow a lockstep graph (KEEP_ALL writers) or make a
wall-clock writer re-send to it; it may miss samples instead. The bringup starts it at
niceness 19 in both time modes: it yields to every node of the flight. With no client
subscribed to a channel, a message costs a callback and nothing more (``forwarded`` counts
what went to clients).
"""

from __future__ import annotations

import sys

from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from hexrotor_control.graph.bag import schema_text
from hexrotor_control.graph.cdr import DecodeError, stamp_ns
from hexrotor_control.graph.nodes.recorder_node import PARAMS as RECORDER_PARAMS
from hexrotor_control.graph.nodes.recorder_node import TF_TYPE, OdometryTf, new_topics, topic_filters
from hexrotor_control.graph.parameters import StartupError, declare
from hexrotor_control.graph.process import run_node
from hexrotor_control.graph.qos import CONTROL_WRITER_DEPTH
from hexrotor_control.laws.params import ParamSpec

#: Messages the server holds per client before it drops the oldest: a second of every topic (the SDK's default, 1024, is a third).
BACKLOG = 4096
DEFAULT_PORT = 8765  # Foxglove's default for a WebSocket connection (hexrotor-bringup --foxglove too)
_FROM_RECORDER = {s.name: s for s in RECORDER_PARAMS}
PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("port", DEFAULT_PORT, 0, 65535, "", "TCP port of the WebSocket server (0: any free port, logged)"),
    ParamSpec("host", "127.0.0.1", description="address to listen on (0.0.0.0: every interface)"),
    _FROM_RECORDER["include_regex"],
    _FROM_RECORDER["exclude_regex"],
    _FROM_RECORDER["record_tf"],
    _FROM_RECORDER["discovery_period"],
)
#: Field types a message's stamp is read from when it is its first field (offset 4 of the CDR sample).
_STAMPED_FIRST = ("std_msgs/Header ", "Header ", "builtin_interfaces/Time ")
ODOMETRY_TYPE = "nav_msgs/msg/Odometry"


def first_field_is_stamp(definition: str) -> bool:
    """True when a ``ros2msg`` schema's first field is a Header or a Time (its sample starts with the stamp)."""
    for raw in definition.splitlines():
        line = raw.split("#", 1)[0].strip()
        if line:
            return line.startswith(_STAMPED_FIRST)
    return False


def _listener(pending: set[str]):  # noqa: ANN202
    """A foxglove-sdk server listener that notes subscriptions in ``pending`` (the server's thread): the node re-sends latched messages."""
    from foxglove.websocket import ServerListener  # its other callbacks: the protocol's no-op defaults

    class Listener(ServerListener):
        def on_subscribe(self, client, channel) -> None:  # noqa: ANN001
            pending.add(channel.topic)

    return Listener()


class FoxgloveNode(Node):
    """Foxglove WebSocket server of the graph's topics (see module docstring)."""

    def __init__(self, **kwargs) -> None:  # noqa: ANN003
        super().__init__("foxglove_node", **kwargs)
        try:
            import foxglove
        except ImportError:
            raise StartupError("the foxglove-sdk package is not installed (pip install foxglove-sdk; it is in requirements.txt)") from None
        p = declare(self, PARAMS)
        self.include, self.exclude = topic_filters(p)
        self._fox = foxglove
        self.fox_context = foxglove.Context()  # its own: several servers in one process do not share channels
        self.latched: dict[str, tuple[bytes, int]] = {}  # topic -> its last message, for clients that subscribe later
        self._resend: set[str] = set()  # latched topics a client subscribed to since the last discovery tick
        try:
            self.server = foxglove.start_server(
                name="hexrotor",
                host=p["host"],
                port=p["port"],
                capabilities=[foxglove.Capability.Time],
                server_listener=_listener(self._resend),
                message_backlog_size=BACKLOG,
                context=self.fox_context,
            )
        except Exception as exc:  # noqa: BLE001 - the SDK raises its own error types (port in use, bad host)
            raise StartupError(f"parameter 'port'/'host': cannot serve on {p['host']}:{p['port']}: {exc}") from None
        self.port = self.server.port
        self.url = f"ws://{'localhost' if p['host'] in ('127.0.0.1', '0.0.0.0') else p['host']}:{self.port}"
        self.record_tf = p["record_tf"]
        self.subs: dict[str, object] = {}
        self.channels: dict[str, object] = {}
        self.forwarded: dict[str, int] = {}
        self.last_ns = 0
        self._tf = None
        self._tf_encode = OdometryTf()
        self.create_timer(p["discovery_period"], self._discover, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.get_logger().info(f"serving every topic live on {self.url} (Foxglove: Open connection -> Foxglove WebSocket)")
        self._discover()

    # ------------------------------------------------------------ channels
    def _channel(self, topic: str, type_name: str, definition: str):  # noqa: ANN202
        schema = self._fox.Schema(name=type_name, encoding="ros2msg", data=definition.encode())
        ch = self._fox.Channel(topic, message_encoding="cdr", schema=schema, context=self.fox_context)
        self.channels[topic] = ch
        self.forwarded[topic] = 0
        return ch

    def _discover(self) -> None:
        while self._resend:  # a latched topic (reference_path): its last message again for the client that just subscribed
            topic = self._resend.pop()
            if topic in self.latched:
                self.channels[topic].log(self.latched[topic][0], log_time=self.latched[topic][1])
        for found in new_topics(self, self.subs, self.include, self.exclude, "serving"):
            self._subscribe(*found)

    def _subscribe(self, topic: str, type_name: str, infos: list, cls: type, definition: str) -> None:  # noqa: ANN001
        latched = all(i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for i in infos)
        if latched:  # reference_path: reliable and transient-local, or the one message is never seen
            qos = QoSProfile(depth=10, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        else:  # a viewer: never a reader a reliable writer has to wait for or re-send to
            qos = QoSProfile(depth=CONTROL_WRITER_DEPTH, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.BEST_EFFORT)
        ch = self._channel(topic, type_name, definition)
        stamped = first_field_is_stamp(definition)
        tf = self.record_tf and type_name == ODOMETRY_TYPE
        clock = type_name == "rosgraph_msgs/msg/Clock"
        cb = self._make_callback(topic, ch, stamped, tf, clock, latched)
        self.subs[topic] = self.create_subscription(cls, topic, cb, qos, raw=True)

    def _make_callback(self, topic: str, ch, stamped: bool, tf: bool, clock: bool, latched: bool):  # noqa: ANN001, ANN202
        def cb(data: bytes) -> None:
            ns = self.last_ns
            if stamped:
                try:
                    ns = stamp_ns(data)
                except DecodeError:
                    pass
                if ns > self.last_ns:
                    self.last_ns = ns
            if latched:
                self.latched[topic] = (data, ns)
            if clock:
                self.server.broadcast_time(ns)
            if ch.has_sinks():  # a client subscribed: otherwise nothing to send
                ch.log(data, log_time=ns)
                self.forwarded[topic] += 1
            if tf:
                self._log_tf(topic, data, ns)

        return cb

    def _log_tf(self, topic: str, data: bytes, ns: int) -> None:
        if self._tf is None:
            self._tf = self._channel("/tf", TF_TYPE, schema_text(TF_TYPE))
        if self._tf.has_sinks():
            self._tf.log(self._tf_encode(topic, data), log_time=ns)
            self.forwarded["/tf"] += 1

    def destroy_node(self) -> None:
        """Stop the server before the node goes."""
        self.server.stop()
        super().destroy_node()


def main(argv: list[str] | None = None) -> int:
    """Console entry point ``foxglove_node``."""
    return run_node(FoxgloveNode, argv)


if __name__ == "__main__":
    sys.exit(main())
