"""Node base classes: :class:`GraphNode`, :class:`ControllerNode` (process running: :mod:`hexrotor_control.graph.process`).

Nothing here computes control; it turns messages into arrays and back.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable, Iterable, Iterator
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import IntegerRange, ParameterDescriptor, ParameterType
from rclpy.clock import Clock, ClockType
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.qos import QoSProfile

from hexrotor_control.graph import cdr
from hexrotor_control.graph.admission import Gate, GuardedSubscription
from hexrotor_control.graph.checks import stamp_problem
from hexrotor_control.graph.lockstep import TickCache
from hexrotor_control.graph.messages import NS_PER_S, to_msg_time
from hexrotor_control.graph.parameters import declare
from hexrotor_control.graph.qos import DIAGNOSTICS_PERIOD_NS, DIAGNOSTICS_TOPIC, guarded_reader_qos, status_name, writer_qos
from hexrotor_control.graph.timing import process_started_at
from hexrotor_control.laws.failsafe import INPUT_PARAMS

#: a node logs a dropped message at most once in this period (:meth:`GraphNode.accept`)
DROP_LOG_PERIOD_NS = 2 * NS_PER_S
#: wall time between two looks at the guarded topics' publishers in the graph (:meth:`GraphNode.guarded_subscription`)
ADMISSION_REFRESH_S = 0.2
#: The status before the ticks goes out this long (s, wall time) after the writer has matched every observer, so the readers have matched it too
STATUS_MATCH_SETTLE_S = 0.5
#: A node process leaving waits at most this long (s, wall time) for its readers to acknowledge what it published (:meth:`GraphNode.wait_delivered`)
DELIVERY_WAIT = 10.0


# ------------------------------------------------------------------ counting


class _CountedPublisher:
    """A publisher that counts what it publishes (for 'messages in the bag = messages published')."""

    def __init__(self, pub, counts: dict[str, int]) -> None:  # noqa: ANN001
        self._pub, self._counts = pub, counts
        self.topic_name = pub.topic_name
        self.msg_type = pub.msg_type
        counts.setdefault(self.topic_name, 0)

    def publish(self, msg) -> None:  # noqa: ANN001
        """Publish a message of the topic's type, or its CDR bytes."""
        self._pub.publish(msg)
        self._counts[self.topic_name] += 1

    def get_subscription_count(self) -> int:
        return self._pub.get_subscription_count()

    def wait_for_all_acked(self, timeout: Duration) -> bool:
        """True once every matched reliable reader has acknowledged every sample published (False after ``timeout``)."""
        return self._pub.wait_for_all_acked(timeout)


class GraphNode(Node):
    """A node of the graph: counts its publications per topic and can write them to ``stats_file``."""

    lockstep = False  # set by a node that answers lockstep ticks ...
    tick: TickCache | None = None  # ... with this cache of the last tick answered
    drains_on_stop = True  # run_node hands SIGINT/SIGTERM to request_stop(): the process leaves once its samples are delivered

    def __init__(self, name: str, **kwargs) -> None:  # noqa: ANN003
        self.created_at = time.monotonic()  # start-up phases (``hexrotor-bringup --timing``)
        self.built_at = float("nan")  # set by whoever built the node, once its constructor returned
        super().__init__(name, **kwargs)
        self.published: dict[str, int] = {}
        desc = ParameterDescriptor(description="write per-topic publication counts here (JSON) at shutdown; empty = off", type=ParameterType.PARAMETER_STRING)
        self._stats_file = self.declare_parameter("stats_file", "", desc).value
        desc = ParameterDescriptor(
            description="observers (recorder, monitor) every publisher must have matched before the node answers a tick (both time modes)",
            type=ParameterType.PARAMETER_INTEGER,
            integer_range=[IntegerRange(from_value=0, to_value=1000, step=1)],
        )
        self.observers = self.declare_parameter("observers", 0, desc).value
        desc = ParameterDescriptor(
            description="viewers (foxglove_node) besides the observers: every publisher waits for their readers too, the sim for no announcement from them",
            type=ParameterType.PARAMETER_INTEGER,
            integer_range=[IntegerRange(from_value=0, to_value=1000, step=1)],
        )
        # a viewer's reader counts in a writer's matched readers: without this, it could stand in
        # for an observer not yet matched, and the samples sent in that gap would be lost to it
        self.viewers = self.declare_parameter("viewers", 0, desc).value
        self._matched = False  # observers_matched() latches it (with no observers, once the extra readers it is asked for have matched)
        self._counted: list[_CountedPublisher] = []
        self.limits: dict[str, Any] = {}
        self.received: dict[str, int] = {}
        self.dropped: dict[str, dict[str, int]] = {}
        self._warned_ns: int | None = None  # when accept() last logged a dropped message (time.monotonic_ns)
        self.diag_pub: _CountedPublisher | None = None
        self._diag_last: tuple[int, str] | None = None
        desc = ParameterDescriptor(
            description="comma-separated nodes admitted on every guarded input besides the graph's own (a teleop node), relative to this namespace",
            type=ParameterType.PARAMETER_STRING,
        )
        extra = self.declare_parameter("extra_publishers", "", desc).value
        desc = ParameterDescriptor(
            description="guarded inputs admit only the graph's publishers and extra_publishers (false: any; hexrotor-bench measures the cost)",
            type=ParameterType.PARAMETER_BOOL,
        )
        self.admission = self.declare_parameter("admission", True, desc).value
        self.gate = Gate(self, (n.strip() for n in extra.split(",")))
        self._guarded: list[GuardedSubscription] = []

    # ------------------------------------------------------------- inputs
    def guarded_subscription(self, msg_type, topic: str, callback, qos: QoSProfile, publishers: tuple[str, ...], raw: bool = False):  # noqa: ANN001, ANN201
        """A subscription admitting only the publishers of ``publishers`` (node names in this namespace) and ``extra_publishers``.

        A sample from any other publisher is refused by its GID before it is read
        (:mod:`hexrotor_control.graph.admission`), counted per publisher and reported on
        ``/diagnostics``; the graph is looked at every :data:`ADMISSION_REFRESH_S` of wall
        time, so an intruder is warned about (once) as soon as it is discovered. On the wall
        clock the reader's history is deepened (:func:`~hexrotor_control.graph.qos.guarded_reader_qos`):
        a flood must not push the graph's own sample out of it.
        """
        if not self.admission:
            return self.create_subscription(msg_type, topic, callback, qos, raw=raw)
        self.gate.guard(topic, publishers)
        sub = GuardedSubscription(self, msg_type, topic, guarded_reader_qos(qos), callback, self.gate, raw)
        if not self._guarded:
            self.create_timer(ADMISSION_REFRESH_S, self.gate.refresh, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self._guarded.append(sub)
        return sub

    def destroy_node(self) -> None:
        """The guarded subscriptions go first (they are rcl subscriptions of this node)."""
        for sub in self._guarded:
            self.remove_waitable(sub)
            sub.destroy()
        self._guarded = []
        super().destroy_node()

    def declare_inputs(self, q: QoSProfile, limits: dict[str, Any] | None = None) -> None:
        """The ``inputs.*`` limits (declared here unless given) and the diagnostics publisher."""
        self.limits = limits if limits is not None else declare(self, INPUT_PARAMS, "inputs.")
        self.diag_pub = self.counted_publisher(DiagnosticArray, DIAGNOSTICS_TOPIC, q)

    def now_ns(self) -> int | None:
        """The time incoming stamps are checked against, None when there is none yet.

        Lockstep: the next tick this node expects (the last one it answered plus its period),
        i.e. its own vehicle's sim time (several vehicles may share one ``/clock`` while each
        sim runs at its own pace; before the first tick, nothing is checked). Wall clock:
        ``/clock`` with ``use_sim_time``; a node on the system clock has nothing to compare
        graph stamps with, so its stamp checks are off (the bringup sets ``use_sim_time``).
        """
        if self.lockstep:
            last = None if self.tick is None else self.tick.last_ns
            return None if last is None else last + self.tick.period_ns
        clock = self.get_clock()
        if not getattr(clock, "ros_time_is_active", False):
            return None
        n = clock.now().nanoseconds
        return n if n > 0 else None

    def count_in(self, topic: str) -> None:
        """Count a message received on ``topic`` (reported on ``/diagnostics``)."""
        self.received[topic] = self.received.get(topic, 0) + 1

    def stamp_ok(self, topic: str, ns: int) -> bool:
        """Count a message on ``topic`` and check its stamp against the node's clock."""
        self.count_in(topic)
        return self.accept(topic, stamp_problem(ns, self.now_ns(), self.limits))

    def accept(self, topic: str, problem: str | None) -> bool:
        """True for a good message; a bad one is counted by reason and logged (at most once per :data:`DROP_LOG_PERIOD_NS`).

        The throttle is a time check here, before the logger: rclpy's own
        (``throttle_duration_sec``) inspects the caller's frame on every call, throttled or not
        (about 0.5 ms), so a flood of bad input would stall the node. The same period on the
        steady clock, one for the node's refusals as rclpy's was for this one call site.
        """
        if problem is None:
            return True
        kind = problem.split(" (")[0]
        per = self.dropped.setdefault(topic, {})
        per[kind] = per.get(kind, 0) + 1
        now = time.monotonic_ns()
        if self._warned_ns is None or now - self._warned_ns >= DROP_LOG_PERIOD_NS:
            self._warned_ns = now
            self.get_logger().warning(f"dropped a message on {topic}: {problem} ({sum(per.values())} dropped on this topic)")
        return False

    def decoded(self, topic: str, read: Callable[[bytes], Any], data: bytes) -> Any | None:
        """A sample taken as bytes, read by ``read`` (:mod:`hexrotor_control.graph.cdr`); an unreadable one is counted and dropped (None)."""
        try:
            return read(data)
        except cdr.DecodeError as exc:
            self.count_in(topic)
            self.accept(topic, f"unreadable sample ({exc})")
            return None

    def diagnostic_values(self, ns: int) -> dict[str, object]:
        """Node-specific values of the diagnostics status (asked only when one is published)."""
        return {}

    def diagnostics(self, ns: int, mode: str, level: bytes = DiagnosticStatus.OK) -> DiagnosticArray | None:
        """A DiagnosticArray when one is due (mode change, or a second since the last), else None."""
        if self.diag_pub is None:
            return None
        last = self._diag_last
        if last is not None and last[1] == mode and ns - last[0] < DIAGNOSTICS_PERIOD_NS:
            return None
        self._diag_last = (ns, mode)
        return self.diagnostic_array(ns, mode, level)

    def diagnostic_array(self, ns: int, mode: str, level: bytes = DiagnosticStatus.OK) -> DiagnosticArray:
        """The node's status stamped ``ns``: ``mode``, :meth:`diagnostic_values`, inputs received and dropped."""
        st = DiagnosticStatus(level=level, name=status_name(self.get_fully_qualified_name()), message=mode, hardware_id="hexrotor")
        kv = {"mode": mode, **self.diagnostic_values(ns)}
        kv.update({f"received {t}": n for t, n in sorted(self.received.items())})
        kv.update({f"dropped {t}: {k}": n for t, per in sorted(self.dropped.items()) for k, n in sorted(per.items())})
        kv.update(self.gate.diagnostic_values())
        st.values = [KeyValue(key=k, value=str(v)) for k, v in kv.items()]
        arr = DiagnosticArray(status=[st])
        arr.header.stamp = to_msg_time(ns)
        return arr

    # ------------------------------------------------------------- start-up
    def announce(self, summary: str) -> None:
        """Say what the node is doing from its first second (call once it is built).

        ``summary`` (law, preset, rates, time mode) is logged once at INFO; ``/diagnostics``
        carry :meth:`waiting_for` at 1 Hz of wall time (a steady timer: there is no sim
        clock before the first tick) until the node's ticks publish their own. Stamped with
        the node's time (0 under ``use_sim_time`` before the first ``/clock``). With
        ``observers`` (the bringup's monitor and recorder), nothing is published before the
        diagnostics writer has matched them all, so every message published is delivered to
        them (published == recorded); the lockstep protocol never waits for these.
        """
        self.get_logger().info(summary)
        self._status_timer = self.create_timer(DIAGNOSTICS_PERIOD_NS / NS_PER_S, self._status_before_ticks, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self._status_before_ticks()

    def waiting_for(self) -> str:
        """What the node waits for before its first tick (the status of :meth:`announce`)."""
        return "starting"

    def _status_before_ticks(self) -> None:
        if self._diag_last is not None or self.diag_pub is None:  # the ticks publish diagnostics now
            self._status_timer.cancel()
            return
        if self.diag_pub.get_subscription_count() < self.observers + self.viewers:
            self._status_matched_at = None
            return  # not every observer would get it (the bag would miss a published message)
        now = time.monotonic()
        if getattr(self, "_status_matched_at", None) is None:
            self._status_matched_at = now
        if self.observers + self.viewers and now - self._status_matched_at < STATUS_MATCH_SETTLE_S:
            return  # matched on this writer's side; a VOLATILE reader drops what comes before it has matched the writer on its own
        ns = self.now_ns()
        if ns is None:
            ns = max(self.get_clock().now().nanoseconds, 0)
        self.diag_pub.publish(self.diagnostic_array(ns, self.waiting_for()))

    def counted_publisher(self, msg_type, topic: str, qos: QoSProfile) -> _CountedPublisher:  # noqa: ANN001
        """``create_publisher`` that counts every publish, with the writer's side of ``qos`` (:func:`writer_qos`)."""
        pub = _CountedPublisher(self.create_publisher(msg_type, topic, writer_qos(qos)), self.published)
        self._counted.append(pub)
        return pub

    def observers_matched(self, extra: dict[str, int] | None = None) -> bool:
        """True once every publisher has matched ``observers`` readers (plus ``extra[topic]``).

        The observers check that their readers have matched each writer; this is the other
        direction: a writer that has not yet matched a reader sends its first samples to
        nobody, and VOLATILE samples are not sent again. Both directions confirmed, nothing
        an observer should record is published before it can be delivered.
        """
        if not self._matched:
            extra = extra or {}
            self._matched = all(p.get_subscription_count() >= self.observers + self.viewers + extra.get(p.topic_name, 0) for p in self._counted)
        return self._matched

    def with_diagnostics(self, out: Iterable[tuple[object, object]], ns: int, mode: str, level: bytes = DiagnosticStatus.OK) -> Iterator[tuple[object, object]]:
        """``out`` (``(publisher, message)`` pairs of a tick's answer), then diagnostics when they are due (lazily, for :meth:`TickCache.answer`)."""
        yield from out
        diag = self.diagnostics(ns, mode, level)
        if diag is not None:
            yield (self.diag_pub, diag)

    def timing(self) -> dict[str, object]:
        """Node-specific timing statistics for :meth:`stats` (none by default)."""
        return {}

    def stats(self) -> dict:
        """What this node did, for the bringup's report (and the benchmark's timing)."""
        out = {"node": self.get_fully_qualified_name(), "published": dict(self.published)}
        out["start_up"] = {"process": process_started_at(), "created": self.created_at, "built": self.built_at}
        timing = self.timing()
        if timing:
            out["timing"] = timing
        if self.dropped:
            out["dropped"] = {t: dict(per) for t, per in self.dropped.items()}
        if self.gate.refused:
            out["refused"] = {t: dict(per) for t, per in self.gate.refused.items()}
        return out

    def request_stop(self) -> None:
        """SIGINT/SIGTERM in a node process (``run_node``): end the run; the process then waits for :meth:`wait_delivered` and leaves."""
        if getattr(self, "exit_code", None) is None:
            self.exit_code = 0

    def wait_delivered(self, timeout: float = DELIVERY_WAIT) -> bool:
        """Wait until every reliable reader matched has acknowledged every sample this node published; False after ``timeout`` s.

        A writer that goes takes with it what its readers have not acknowledged yet: a
        recorder starved of CPU (a loaded machine) that had not taken the last ticks before
        the sim's process ended never got them. Once acknowledged, a sample is in the
        reader's own history and survives its writer.
        """
        end = time.monotonic() + timeout
        return all(p.wait_for_all_acked(Duration(seconds=max(0.0, end - time.monotonic()))) for p in self._counted)

    def write_stats(self, stats: dict | None = None) -> None:
        """Write ``stats`` (default: :meth:`stats` now) to ``stats_file`` if one was given."""
        if self._stats_file:
            tmp = f"{self._stats_file}.tmp"
            with open(tmp, "w", encoding="utf-8") as f:
                json.dump(self.stats() if stats is None else stats, f)
            os.replace(tmp, self._stats_file)
