"""Frames, topic names and QoS profiles of the graph."""

from __future__ import annotations

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

WORLD_FRAME = "world"
BODY_FRAME = "base_link"
ROTOR_NAMES = [f"rotor_{i}" for i in range(1, 7)]

#: Wall-clock traffic: reliable, short queue; a slow subscriber must not stall the vehicle.
CONTROL_QOS = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST)
#: Wall-clock writers keep more than their readers: the last second at the attitude rate.
#: A reliable observer (monitor, recorder) that stalls, for a disk flush or a full garbage
#: collection, has what it missed re-sent from this history instead of losing it (10 samples
#: are 40 ms at 250 Hz). KEEP_LAST never blocks the writer, and a controller's own reader
#: still keeps only its last 10.
CONTROL_WRITER_DEPTH = 250
#: Lockstep traffic: reliable and KEEP_ALL, so nothing is dropped for a slow subscriber
#: (the recorder included): the graph runs at the pace of its slowest member instead.
LOCKSTEP_QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_ALL)


#: Latched topics (``recorder/ready``, ``reference_path``): a late subscriber still gets the last message.
LATCHED_QOS = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST, durability=DurabilityPolicy.TRANSIENT_LOCAL)
READY_TOPIC = "recorder/ready"
#: Each node's input counters and failsafe mode (diagnostic_msgs/DiagnosticArray). Absolute, whatever the
#: namespace: diagnostic_aggregator, rqt_robot_monitor and Foxglove's Diagnostics panel read ``/diagnostics``.
DIAGNOSTICS_TOPIC = "/diagnostics"
DIAGNOSTICS_PERIOD_NS = 1_000_000_000  # every second of graph time, and on every mode change


#: the graph's nodes (names in a vehicle's namespace)
GRAPH_NODES = ("sim_node", "trajectory_node", "position_node", "attitude_node")


def publishers_of(topic: str) -> tuple[str, ...]:
    """The graph's nodes that publish ``topic`` (a vehicle's topic, as the nodes name it): whom a reader of it admits."""
    if topic in ("odometry", "/clock"):
        return ("sim_node",)
    if topic in ("command/trajectory", "reference_path"):
        return ("trajectory_node",)
    if topic in ("command/attitude", "command/thrust"):
        return ("position_node", "trajectory_node")  # (the trajectory node's in an attitude-only scenario)
    if topic == "command/motor_speed" or topic.startswith("debug/attitude/"):
        return ("attitude_node",)
    if topic.startswith("debug/position/"):
        return ("position_node",)
    return ()


def status_name(fully_qualified: str) -> str:
    """A node's status name on :data:`DIAGNOSTICS_TOPIC`: its namespace and name, ``uav1/position_node`` (every vehicle shares the topic)."""
    return fully_qualified.lstrip("/")


def status_namespace(name: str) -> str:
    """The namespace of a :func:`status_name` (``uav1``; empty for the root namespace)."""
    return name.rpartition("/")[0]


def qos(lockstep: bool) -> QoSProfile:
    """QoS of every control topic in the given time mode (a graph node's publishers deepen it: :func:`writer_qos`)."""
    return LOCKSTEP_QOS if lockstep else CONTROL_QOS


#: Wall-clock readers of guarded inputs keep this many samples: the history is shared by every writer of
#: the topic, so a flood of more samples than it holds between two takes would push the graph's own
#: sample out; at 1 kHz of flood a node must stall for 100 ms before that can happen (10 samples: 10 ms).
GUARDED_READER_DEPTH = 100


def guarded_reader_qos(q: QoSProfile) -> QoSProfile:
    """The reader's side of ``q`` for a guarded input: a ``KEEP_LAST`` history at least :data:`GUARDED_READER_DEPTH` deep."""
    if q.history != HistoryPolicy.KEEP_LAST or q.depth >= GUARDED_READER_DEPTH:
        return q
    return QoSProfile(depth=GUARDED_READER_DEPTH, reliability=q.reliability, history=q.history, durability=q.durability)


def writer_qos(q: QoSProfile) -> QoSProfile:
    """The publisher's side of ``q``: a ``KEEP_LAST`` history at least :data:`CONTROL_WRITER_DEPTH` deep."""
    if q.history != HistoryPolicy.KEEP_LAST or q.depth >= CONTROL_WRITER_DEPTH:
        return q
    return QoSProfile(depth=CONTROL_WRITER_DEPTH, reliability=q.reliability, history=q.history, durability=q.durability)
