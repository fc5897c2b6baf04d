"""What the two controller nodes (position_node, attitude_node) share: odometry intake, the tick, the wait for a second input."""

from __future__ import annotations

import time

from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rclpy.qos import QoSProfile

from hexrotor_control.graph import cdr
from hexrotor_control.graph.checks import odometry_values_problem
from hexrotor_control.graph.messages import NS_PER_S
from hexrotor_control.graph.node import GraphNode
from hexrotor_control.graph.qos import BODY_FRAME, WORLD_FRAME
from hexrotor_control.graph.series import from_msg_time, odometry_values
from hexrotor_control.graph.timing import PeriodMonitor
from hexrotor_control.laws.failsafe import NOMINAL


class ControllerNode(GraphNode):
    """What position_node and attitude_node share: odometry intake, the tick, the wait for a second input.

    In both time modes the odometry sample stamped on this loop's grid triggers the loop
    (a control update per sim tick, as on a vehicle whose controller runs on each state
    estimate). Lockstep also waits for the tick's second input; the wall clock goes on with
    the latest, and a ROS timer only notices when odometry stops coming, so the failsafe
    engages.

    A subclass sets ``odom_link`` (:class:`~hexrotor_control.graph.checks.Link` of good odometry
    samples as :func:`~hexrotor_control.graph.series.odometry_values`; converted when a tick uses them), ``tick`` (:class:`TickCache`),
    ``wait`` (:class:`InputWait` of the input a tick may wait for, named ``waits_for``) and
    ``lockstep``, calls :meth:`start_ticks`, and provides :meth:`tick_ready`,
    :meth:`input_seen` and ``_compute(ns)``.
    """

    waits_for = "input"
    tick_ns: int | None = None  # the odometry tick to answer next
    period: PeriodMonitor | None = None  # wall-time jitter of the loop and ticks it skipped

    def timing(self) -> dict[str, object]:
        """The loop's period jitter (wall time between consecutive ticks) and skipped ticks."""
        return {} if self.period is None else {"period": self.period.summary()}

    odometry_timeout = 0.1  # s, set from the node's failsafe parameters

    def start_ticks(self, rate: float) -> None:
        """Lockstep: a steady timer that gives up on a missing input; wall clock: the odometry watchdog at ``rate``."""
        if self.lockstep:
            self.create_timer(0.05, self._check_wait, clock=Clock(clock_type=ClockType.STEADY_TIME))
        else:
            self.create_timer(1.0 / rate, self._watchdog)

    def tick_ready(self, ns: int) -> bool:
        """Lockstep: True when everything tick ``ns`` needs besides its odometry is in."""
        raise NotImplementedError

    def input_seen(self) -> bool:
        """True once the waited-for input has arrived at least once (before that, nothing is computed)."""
        raise NotImplementedError

    def _compute(self, ns: int) -> None:
        raise NotImplementedError

    def waiting_for(self) -> str:
        """Before the first tick: ``waiting for odometry``, then for the second input (``waits_for``)."""
        if not self.received.get("odometry"):
            return "waiting for odometry"
        if not self.input_seen():
            return f"waiting for a {self.waits_for}"
        return f"waiting for the {self.waits_for} of a tick"

    def time_mode(self) -> str:
        """``lockstep, sim time`` / ``wall clock, sim time`` / ... for the start-up line."""
        sim = self.get_parameter("use_sim_time").value
        return f"{'lockstep' if self.lockstep else 'wall clock'}, {'sim time (/clock)' if sim else 'system time'}"

    def subscribe_odometry(self, q: QoSProfile) -> None:
        """``odometry`` taken as bytes and read by :func:`hexrotor_control.graph.cdr.read_odometry_values` (every sample, a fraction of rclpy's cost)."""
        self.guarded_subscription(Odometry, "odometry", self._on_odometry_data, q, ("sim_node",), raw=True)

    def _on_odometry_data(self, data: bytes) -> None:
        sample = self.decoded("odometry", cdr.read_odometry_values, data)
        if sample is not None:
            self._on_odometry_sample(*sample)

    def _on_odometry(self, msg: Odometry) -> None:
        """An Odometry message object (tools, tests): the same path as the bytes."""
        self._on_odometry_sample(from_msg_time(msg.header.stamp), msg.header.frame_id, msg.child_frame_id, odometry_values(msg))

    def _on_odometry_sample(self, ns: int, frame_id: str, child_frame_id: str, values: tuple[float, ...]) -> None:
        """One odometry sample: checked, kept in ``odom_link`` as its :func:`~hexrotor_control.graph.series.odometry_values`, and the tick it marks."""
        if not self.observers_matched():
            return  # the start (both time modes): the sim re-sends tick 0 until it is answered
        if not self.stamp_ok("odometry", ns):
            return
        if self.accept("odometry", odometry_values_problem(frame_id, child_frame_id, values, self.limits, WORLD_FRAME, BODY_FRAME)):
            self.odom_link.offer(ns, values)
        if self.tick.due(ns):  # a bad sample still marks the tick (the sim owns time)
            self.tick_ns = ns
            self._try()

    def _try(self) -> None:
        ns = self.tick_ns
        # pending, not due: _try also runs when another input arrives (a reference before its
        # tick's odometry); that must not replay the last answer, which is for re-sent ticks
        if ns is None or not self.tick.pending(ns):
            return
        if self.lockstep:
            if self.wait.blocks(self.tick_ready(ns)):
                return  # wait for this tick's input
        elif not self.input_seen():
            return  # as in lockstep: nothing is computed before the first input (the sim holds hover)
        if self.period is None:
            self.period = PeriodMonitor(self.tick.period_ns)
        self.period.tick(ns, time.perf_counter_ns())
        self._compute(ns)

    def _check_wait(self) -> None:
        """Lockstep: an input that has not come for ``failsafe.input_wait`` s of wall time is given up on."""
        if self.wait.expired():
            self.get_logger().error(f"no {self.waits_for} for tick {self.tick_ns / NS_PER_S:.3f} s after {self.wait.limit} s of wall time: going on without it")
            self._try()

    def _watchdog(self) -> None:
        """Wall clock: odometry drives the loop; when none has come for ``failsafe.odometry_timeout``, compute on the clock."""
        now = self.get_clock().now().nanoseconds
        last = self.tick.last_ns
        if last is not None and now - last > self.odometry_timeout * NS_PER_S and self.input_seen():
            self._compute(now)  # the odometry is older than its timeout: the failsafe engages

    def log_mode(self, before: str, mode: str, ns: int, ages: dict[str, float]) -> None:
        """Log a failsafe mode change (error into a failsafe, info out of it)."""
        text = f"failsafe: {before} -> {mode} at t={ns / NS_PER_S:.3f} s ({', '.join(f'{k} age {v:.3f} s' for k, v in ages.items())})"
        if mode == NOMINAL:
            self.get_logger().info(text)
        else:
            self.get_logger().error(text)
