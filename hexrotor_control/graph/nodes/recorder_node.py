"""recorder_node: records the graph's topics into a rosbag2-compatible MCAP bag (no rosbag2 needed).

* discovers topics periodically and subscribes to each one matching ``include_regex`` and
  not ``exclude_regex`` with a *serialized* (raw) subscription: the bag holds the
  publishers' CDR bytes unchanged;
* asks for the publisher's reliability and durability, with ``KEEP_ALL`` history, so a
  reliable lockstep publisher never drops a message for it;
* adds ``/tf`` (tf2_msgs/TFMessage, ``world`` -> ``base_link``) made from each odometry
  message, for Foxglove's 3D panel: tf2_msgs has no Python wheel off a ROS machine, so the
  recorder writes its schema and CDR itself;
* announces itself on ``recorder/ready`` once every topic in ``expect_topics`` has matched
  a publisher (the lockstep sim waits for that, so the bag starts at tick 0);
* stores what made the bag (:mod:`hexrotor_control.graph.provenance`) as soon as it knows it: at
  start the scenario file (``scenario``) and the version, commit, libraries, command line
  and machine; then every other node's parameters, asked over its parameter services once
  it is discovered (``ready`` waits up to ``parameters_wait`` s for those answers);
* on SIGINT or SIGTERM it first takes what is still on its way to it (until it holds the
  counts of ``stop_counts_file`` when the stopper wrote one, at most ``DRAIN_CAP_COUNTED`` s;
  else until ``DRAIN_QUIET`` s pass without a message after the request, at most ``DRAIN_CAP`` s; a second
  signal: at once), then finishes the
  bag (summary, indexes, ``metadata.yaml``) and only then writes its ``stats_file``, so that
  file's appearance says the bag can be read. The bringup gives it the counts: composed, it
  stops the recorder first, while every writer is up; one process per node, the nodes leave
  first, each once its readers acknowledged what it published (a writer that goes takes its
  unacknowledged samples with it). Either way a recorder that fell behind (a loaded machine)
  still holds every message published; after a SIGKILL every chunk written before the kill is on disk and
  ``hexrotor-bag recover`` rebuilds a complete bag from them.

Bad output (missing and uncreatable, unwritable, or less than ``min_free_mb`` free) stops
the node at start with a message naming the problem.
"""

from __future__ import annotations

import json
import re
import signal
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass

from rcl_interfaces.srv import GetParameters, ListParameters
from rclpy.clock import Clock, ClockType
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.parameter import parameter_value_to_python
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import Header

from hexrotor_control.graph import cdr, provenance
from hexrotor_control.graph.bag import BagError, BagWriter, qos_dict, schema_text
from hexrotor_control.graph.messages import message_class
from hexrotor_control.graph.node import GraphNode
from hexrotor_control.graph.parameters import StartupError, declare
from hexrotor_control.graph.process import run_node
from hexrotor_control.graph.qos import LATCHED_QOS, READY_TOPIC
from hexrotor_control.laws.params import ParamSpec
from hexrotor_sim.scenarios.schema import ScenarioError

PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("output_dir", "bags", description="folder that receives the bag directory"),
    ParamSpec("bag_name", "", description="bag directory name (default: hexrotor_<date>_<time>)"),
    ParamSpec("include_regex", ".*", description="record topics whose full name matches this"),
    ParamSpec("exclude_regex", "^/(rosout|parameter_events)$|/recorder/ready$", description="and does not match this"),
    ParamSpec("expect_topics", "", description="comma-separated topic names that must be matched before announcing ready"),
    ParamSpec("record_tf", True, description="write /tf (world -> base_link) derived from odometry"),
    ParamSpec("chunk_size", 262144, 1024, 2**30, "bytes", "message bytes per MCAP chunk (smaller loses less on SIGKILL)"),
    ParamSpec("compression", "zstd", description="chunk compression", choices=("zstd", "lz4", "none")),
    ParamSpec("min_free_mb", 50.0, 0.0, 1e9, "MiB", "refuse to start with less free disk space than this"),
    ParamSpec("discovery_period", 0.1, 0.01, 60.0, "s", "how often to look for new topics (wall time)"),
    ParamSpec("run_info", "", description="key=value pairs, comma-separated, stored in the bag (scenario, laws, preset)"),
    ParamSpec("scenario", "", description="scenario name or file flown: its file is attached to the bag (empty = none)"),
    ParamSpec("command_line", "", description="command line stored in the bag (empty = this process's)"),
    ParamSpec("parameters_wait", 2.0, 0.0, 60.0, "s", "before announcing ready, wait at most this long (wall time) for the nodes' parameters"),
    ParamSpec(
        "graph_nodes",
        "",
        description="comma-separated nodes whose publications are recorded (relative to this namespace); others' are counted, not recorded (empty: all)",
    ),
    ParamSpec(
        "stop_counts_file",
        "",
        description="read on a stop request if it exists: JSON {topic: messages published}; the bag is finished once it holds them (else on a quiet spell)",
    ),
)

TF_TYPE = "tf2_msgs/msg/TFMessage"
#: On a stop request: the bag is finished once no message came for this long (s, wall time) ...
DRAIN_QUIET = 0.25
#: ... or this long after the request, whatever still comes (a graph that keeps flying)
DRAIN_CAP = 3.0
#: With the stopper's counts (``stop_counts_file``) no quiet spell ends the drain, only the counts or this (s)
DRAIN_CAP_COUNTED = 30.0


def _policy(p) -> str:  # noqa: ANN001
    return p.name.lower()


def topic_filters(p: dict) -> tuple[re.Pattern, re.Pattern | None]:
    """The ``include_regex`` and ``exclude_regex`` parameters compiled (None: no exclusion); a bad one is a :class:`StartupError`."""
    try:
        return re.compile(p["include_regex"]), (re.compile(p["exclude_regex"]) if p["exclude_regex"] else None)
    except re.error as exc:
        raise StartupError(f"parameter 'include_regex'/'exclude_regex': {exc}") from None


def new_topics(node: Node, known: dict[str, object], include: re.Pattern, exclude: re.Pattern | None, what: str) -> Iterator[tuple[str, str, list, type, str]]:
    """Topics ``node`` sees that are not in ``known``, match ``include`` and not ``exclude``, and have a publisher.

    Yields ``(topic, type name, publishers' info, message class, ros2msg schema)`` (the recorder's
    and foxglove_node's discovery). A topic whose type has no message class or definition here is
    logged (``not <what> <topic>``) and set to None in ``known``, so it is not tried again.
    """
    for topic, types in node.get_topic_names_and_types():
        if topic in known or not types or not include.search(topic) or (exclude and exclude.search(topic)):
            continue
        infos = node.get_publishers_info_by_topic(topic)
        if not infos:
            continue  # only subscribers so far: wait for a publisher to learn its QoS
        type_name = types[0]
        try:
            cls = message_class(type_name)
            definition = schema_text(type_name)
        except (ImportError, AttributeError, BagError) as exc:
            node.get_logger().warning(f"not {what} {topic} ({type_name}): {exc}")
            known[topic] = None
            continue
        yield topic, type_name, infos, cls, definition


@dataclass
class _ParameterQuery:
    """One node's parameters, asked over its parameter services: list, then get."""

    node: str
    list_client: object
    get_client: object
    names: list[str] | None = None
    state: str = "waiting"  # waiting -> listing -> getting -> done (or failed)


class OdometryTf:
    """``/tf`` (``world`` -> ``base_link``, the child under the odometry topic's namespace) from odometry samples, as CDR bytes.

    Read and written with :mod:`hexrotor_control.graph.cdr` (a few microseconds a sample: it
    runs for every odometry sample of the recorder and of foxglove_node).
    """

    def __init__(self) -> None:
        self._writers: dict[tuple[str, str], cdr.TFMessageWriter] = {}

    def __call__(self, topic: str, data: bytes) -> bytes:
        """The TFMessage of one odometry sample published on ``topic``."""
        ns, frame, child, values = cdr.read_odometry_values(data)
        space = topic.rsplit("/", 1)[0].strip("/")
        key = (frame, f"{space}/{child}" if space else child)
        writer = self._writers.get(key)
        if writer is None:
            writer = self._writers[key] = cdr.TFMessageWriter(*key)
        return writer.pack(ns, values[0:3], values[3:7])


class RecorderNode(GraphNode):
    """Bag recorder (see module docstring)."""

    def __init__(self, **kwargs) -> None:  # noqa: ANN003
        super().__init__("recorder_node", **kwargs)
        p = declare(self, PARAMS)
        self.include, self.exclude = topic_filters(p)
        name = p["bag_name"] or time.strftime("hexrotor_%Y%m%d_%H%M%S")
        try:
            self.bag = BagWriter(p["output_dir"], name, p["chunk_size"], int(p["min_free_mb"] * 2**20), p["compression"])
        except BagError as exc:
            raise StartupError(f"parameter 'output_dir': {exc}") from None
        try:
            info = dict(kv.split("=", 1) for kv in p["run_info"].split(",") if kv.strip())
        except ValueError:
            raise StartupError(f"parameter 'run_info' must be key=value pairs, got {p['run_info']!r}") from None
        self.bag.custom_data.update(info)
        self._describe_bag(p["scenario"], p["command_line"])
        self.get_logger().info(f"recording to {self.bag.path}")
        self.parameters_wait = p["parameters_wait"]
        self._counts_file = p["stop_counts_file"]
        self._expected: dict[str, int] | None = None  # what the stopper published, per topic
        self._stats_due: dict | None = None
        self.queries: dict[str, _ParameterQuery] = {}
        self._topics_matched_at: float | None = None
        self.record_tf = p["record_tf"]
        self.expect = [self.resolve_topic_name(t.strip()) for t in p["expect_topics"].split(",") if t.strip()]
        self.graph_nodes = tuple(n.strip() for n in p["graph_nodes"].split(",") if n.strip())
        self.subs: dict[str, object] = {}
        self.recorded: dict[str, int] = {}
        self.lost: dict[str, int] = {}  # messages the middleware says never reached a subscription (rosbag2's messages-lost event)
        self._tf_topic = None
        self._tf_encode = None
        self.ready = False
        self.exit_code: int | None = None  # set once a stop request has been drained (run_node ends the process)
        self._stop_requested: float | None = None
        self._last_message = time.monotonic()
        self._ready_pub = self.create_publisher(Header, READY_TOPIC, LATCHED_QOS)
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.create_timer(p["discovery_period"], self._discover, clock=steady)
        self._discover()

    # ------------------------------------------------------------ provenance
    def _describe_bag(self, scenario: str, command_line: str) -> None:
        """What made the bag, written at start: the summary, provenance and the scenario file."""
        prov = provenance.provenance(command_line or None)
        if scenario:
            try:
                sc, text, name = provenance.scenario_source(scenario)
            except (ScenarioError, OSError) as exc:
                raise StartupError(f"parameter 'scenario': {exc}") from None
            self.bag.add_attachment(name, text.encode("utf-8"), provenance.YAML_MEDIA_TYPE, time.time_ns())
            self.bag.custom_data.setdefault("scenario", sc.name)
            self.bag.custom_data["scenario_file"] = name
        self.bag.add_metadata(provenance.PROVENANCE_RECORD, prov)
        keep = ("hexrotor_version", "git_commit", "numpy_version", "numba_version", "rclpy_version", "command_line", "host")
        self.bag.custom_data.update({k: prov[k] for k in keep})
        self.bag.write_summary()

    def _query_parameters(self) -> None:
        """Ask every node discovered (but this one) for its parameters; store each answer in the bag as it comes."""
        me = self.get_fully_qualified_name()
        for name, ns in self.get_node_names_and_namespaces():
            fqn = f"{ns.rstrip('/')}/{name}"
            if fqn == me or fqn in self.queries or name.startswith("_"):
                continue
            self.queries[fqn] = _ParameterQuery(
                fqn, self.create_client(ListParameters, f"{fqn}/list_parameters"), self.create_client(GetParameters, f"{fqn}/get_parameters")
            )
        for q in self.queries.values():
            if q.state == "waiting" and q.list_client.service_is_ready() and q.get_client.service_is_ready():
                q.state = "listing"
                q.list_client.call_async(ListParameters.Request()).add_done_callback(lambda f, q=q: self._on_list(q, f))

    def _on_list(self, q: _ParameterQuery, future) -> None:  # noqa: ANN001
        try:
            q.names = sorted(future.result().result.names)
        except Exception as exc:  # noqa: BLE001 - the node went away: its parameters are not in the bag
            q.state = "failed"
            self.get_logger().warning(f"no parameters from {q.node}: {exc}")
            return
        q.state = "getting"
        q.get_client.call_async(GetParameters.Request(names=q.names)).add_done_callback(lambda f, q=q: self._on_get(q, f))

    def _on_get(self, q: _ParameterQuery, future) -> None:  # noqa: ANN001
        try:
            values = {n: parameter_value_to_python(v) for n, v in zip(q.names, future.result().values)}
        except Exception as exc:  # noqa: BLE001
            q.state = "failed"
            self.get_logger().warning(f"no parameters from {q.node}: {exc}")
            return
        if self.bag.closed:
            return
        values = {k: list(v) if isinstance(v, tuple) else v for k, v in values.items()}
        name = f"{provenance.PARAMETERS_PREFIX}{q.node.strip('/')}.yaml"
        self.bag.add_attachment(name, provenance.parameters_file(q.node, values).encode(), provenance.YAML_MEDIA_TYPE, time.time_ns())
        self.bag.add_metadata(f"{provenance.PARAMETERS_RECORD_PREFIX}{q.node}", provenance.parameters_record(values))
        q.state = "done"
        done = sorted(n for n, x in self.queries.items() if x.state == "done")
        self.bag.custom_data["parameters_of"] = ", ".join(done)

    def parameters_pending(self) -> bool:
        """True while a node discovered has not answered for its parameters."""
        return any(q.state not in ("done", "failed") for q in self.queries.values())

    # ------------------------------------------------------------ stopping
    def request_stop(self) -> None:
        """SIGINT/SIGTERM (``run_node``): finish once what is on its way is in (see module docstring); a second request: at once."""
        if self._stop_requested is not None:
            self.exit_code = 0
            return
        self._stop_requested = time.monotonic()
        self._expected = self._stop_counts()
        if self._drained():
            self.exit_code = 0

    def _stop_counts(self) -> dict[str, int] | None:
        """The stopper's published counts of the topics this recorder records (None without a readable file)."""
        try:
            with open(self._counts_file, encoding="utf-8") as f:
                counts = json.load(f)
        except (OSError, ValueError):
            return None
        if not isinstance(counts, dict):
            return None
        return {t: int(n) for t, n in counts.items() if self.include.search(t) and not (self.exclude and self.exclude.search(t))}

    def _drained(self) -> bool:
        now = time.monotonic()
        if self._expected is not None:  # everything published is in the bag, whatever the gaps between messages (a starved process)
            return all(self.recorded.get(t, 0) >= n for t, n in self._expected.items()) or now - self._stop_requested >= DRAIN_CAP_COUNTED
        # quiet since the request, not only since the last message: a starved recorder handles the signal before its queued messages
        return now - max(self._last_message, self._stop_requested) >= DRAIN_QUIET or now - self._stop_requested >= DRAIN_CAP

    # ------------------------------------------------------------ discovery
    def _discover(self) -> None:
        if self._stop_requested is not None:
            if self._drained():
                self.exit_code = 0
            return
        for found in new_topics(self, self.subs, self.include, self.exclude, "recording"):
            self._subscribe(*found)
        self._query_parameters()
        if self.ready or not all(t in self.subs and self.subs[t].get_publisher_count() >= 1 for t in self.expect):
            return
        if self._topics_matched_at is None:
            self._topics_matched_at = time.monotonic()
        if self.parameters_pending() and time.monotonic() - self._topics_matched_at < self.parameters_wait:
            return  # a moment for the parameters: the flight starts once they are in the bag
        self.ready = True
        msg = Header(frame_id=self.get_fully_qualified_name())
        msg.stamp = self.get_clock().now().to_msg()
        self._ready_pub.publish(msg)
        params = sum(q.state == "done" for q in self.queries.values())
        self.get_logger().info(f"ready: {len(self.subs)} topics matched, parameters of {params} of {len(self.queries)} nodes in the bag")

    def _subscribe(self, topic: str, type_name: str, infos: list, cls: type, definition: str) -> None:  # noqa: ANN001
        offered = [
            qos_dict(
                _policy(i.qos_profile.history),
                i.qos_profile.depth,
                _policy(i.qos_profile.reliability),
                _policy(i.qos_profile.durability),
                _policy(i.qos_profile.liveliness),
            )
            for i in infos
        ]
        reliable = any(i.qos_profile.reliability == ReliabilityPolicy.RELIABLE for i in infos)
        latched = all(i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for i in infos)
        qos = QoSProfile(
            depth=1,
            history=HistoryPolicy.KEEP_ALL,
            reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
            durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
        )
        type_hash = str(infos[0].topic_type_hash)
        entry = self.bag.add_topic(topic, type_name, offered, type_hash, definition)
        self.recorded[topic] = 0
        tf = self.record_tf and type_name == "nav_msgs/msg/Odometry"
        if self.graph_nodes:  # an intruder's samples would stand in the bag for the graph's (same topic, same stamps)
            self.subs[topic] = self.guarded_subscription(cls, topic, self._make_callback(entry, tf), qos, self.graph_nodes, raw=True)
        else:
            events = SubscriptionEventCallbacks(message_lost=lambda info, t=topic: self._on_lost(t, info.total_count_change))
            self.subs[topic] = self.create_subscription(cls, topic, self._make_callback(entry, tf), qos, raw=True, event_callbacks=events)

    def _on_lost(self, topic: str, n: int) -> None:
        self.lost[topic] = self.lost.get(topic, 0) + n
        self.get_logger().warning(f"the middleware lost {n} message(s) on {topic} before the recorder ({self.lost[topic]} in all)")

    # ------------------------------------------------------------- writing
    def _make_callback(self, entry, tf: bool):  # noqa: ANN001, ANN202
        def cb(data: bytes) -> None:
            now = time.time_ns()
            self.recorded[entry.name] += 1  # received: the bag's own count (``written``) says what it holds
            self.bag.write(entry, data, now)
            if tf:
                self._write_tf(entry.name, data, now)
            self._last_message = time.monotonic()
            if self._stop_requested is not None and self.exit_code is None and self._drained():
                self.exit_code = 0

        return cb

    def _write_tf(self, topic: str, data: bytes, now: int) -> None:
        if self._tf_topic is None:
            self._tf_topic = self.bag.add_topic("/tf", TF_TYPE, [qos_dict("keep_last", 100, "reliable", "volatile")], "", schema_text(TF_TYPE))
            self._tf_encode = OdometryTf()
            self.recorded["/tf"] = 0
        self.bag.write(self._tf_topic, self._tf_encode(topic, data), now)
        self.recorded["/tf"] += 1

    def stats(self) -> dict:
        """Publication counts plus, per topic, messages received (``recorded``), written to the bag (``written``), lost on the way (``lost``); the bag."""
        written = {name: t.count for name, t in self.bag.topics.items()}
        return {**super().stats(), "recorded": dict(self.recorded), "written": written, "lost": dict(self.lost), "bag": str(self.bag.path)}

    def write_stats(self) -> None:
        """Keep :meth:`stats` to write once the bag is complete (:meth:`destroy_node`): the file's appearance tells the bringup it can read the bag."""
        self._stats_due = self.stats()

    def destroy_node(self) -> None:
        """Finish the bag before the node goes, then write the stats kept by :meth:`write_stats`.

        SIGINT and SIGTERM are blocked while the bag is finished: a second signal (a user's
        second Ctrl-C, the bringup stopping the graph, the parent dying) would otherwise
        hit the default handler, which rclpy restores at shutdown, and cut the summary off.
        They stay pending and take effect once the bag is complete.
        """
        blocked = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})
        try:
            path = self.bag.close()
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, blocked)
        print(f"[recorder_node] bag complete: {path} ({sum(self.recorded.values())} messages)", file=sys.stderr)  # rosout may be gone
        if self._stats_due is not None:
            super().write_stats(self._stats_due)
        super().destroy_node()


def main(argv: list[str] | None = None) -> int:
    """Console entry point ``recorder_node``."""
    return run_node(RecorderNode, argv)


if __name__ == "__main__":
    sys.exit(main())
