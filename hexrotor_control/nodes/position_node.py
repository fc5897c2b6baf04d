"""position_node: position law + attitude calculation, with input checks and a failsafe.

Subscribes ``odometry`` and ``command/trajectory``; publishes ``command/attitude``
(geometry_msgs/QuaternionStamped) and ``command/thrust`` (geometry_msgs/Vector3Stamped,
z = collective thrust in N), stamped with the tick they answer, the law's internals on
``debug/position/{sliding_surface,disturbance_estimate,force}`` (Vector3Stamped) and
``diagnostics`` (input counters and failsafe mode).

Every input is checked (``hexrotor_control.safety``); a bad message is dropped and counted.
The failsafe (:class:`~hexrotor_control.safety.PositionFailsafe`) holds the position where
the reference was lost, or sends a level hover setpoint when the odometry is stale.

Lockstep: computes when the odometry and the reference stamped with the same position
tick are both in (once references have been flowing, a missing one is waited for at most
``failsafe.input_wait`` seconds of wall time). Wall clock: a ROS timer at ``position_rate``
with the latest of each. The reference is shifted to the odometry sample's stamp with its
own velocity and acceleration (second order), so a reference up to a period older does not
show up as a tracking error.
"""

from __future__ import annotations

import sys

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import QuaternionStamped, Vector3Stamped
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from trajectory_msgs.msg import MultiDOFJointTrajectory

from hexrotor_control.loops import POSITION_NODE_PARAMS, LoopConfig, PositionLoop, position_groups
from hexrotor_control.params import ParameterError, ParamSpec
from hexrotor_control.safety import NOMINAL, Link, PositionFailsafe, odometry_problem, trajectory_problem
from hexrotor_control.types import PositionReference
from hexrotor_sim.scenario import ScenarioError, load
from hexrotor_sim.vehicle import nominal_airframe

from .common import (
    BODY_FRAME,
    NS_PER_S,
    WORLD_FRAME,
    GraphNode,
    StartupError,
    declare,
    declare_groups,
    from_msg_time,
    odometry_arrays,
    qos,
    run_node,
    setpoint_msgs,
    trajectory_reference,
    vector_msg,
)
from .lockstep import InputWait, TickCache

PARAMS: tuple[ParamSpec, ...] = (
    *POSITION_NODE_PARAMS,
    ParamSpec("lockstep", True, description="answer odometry ticks instead of a timer"),
    ParamSpec("scenario", "", description="scenario whose message faults act on the inputs (empty = none)"),
)
_LEVELS = {NOMINAL: DiagnosticStatus.OK, "reference_lost": DiagnosticStatus.WARN, "odometry_lost": DiagnosticStatus.ERROR}


def shifted(ref: PositionReference, dt: float) -> PositionReference:
    """``ref`` moved ``dt`` seconds along its own velocity and acceleration (second order)."""
    if dt == 0.0:
        return ref
    return PositionReference(
        ref.position + ref.velocity * dt + 0.5 * ref.acceleration * dt * dt,
        ref.velocity + ref.acceleration * dt,
        ref.acceleration,
        ref.yaw + ref.yaw_rate * dt,
        ref.yaw_rate,
    )


class PositionNode(GraphNode):
    """Position controller node (see module docstring)."""

    def __init__(self, **kwargs) -> None:  # noqa: ANN003
        super().__init__("position_node", **kwargs)
        own = declare(self, PARAMS)
        groups = declare_groups(self, position_groups())
        lockstep = own.pop("lockstep")
        scenario = own.pop("scenario")
        try:
            sc = load(scenario) if scenario else None
        except ScenarioError as exc:
            raise StartupError(f"parameter 'scenario': {exc}") from None
        q = qos(lockstep)
        try:
            cfg = LoopConfig.from_trees({**own, **groups}, None)
        except (ParameterError, ValueError) as exc:
            raise StartupError(str(exc)) from None
        af = nominal_airframe()
        self.loop = PositionLoop(cfg, af)
        self.failsafe = PositionFailsafe(groups["failsafe"], af.mass, af.gravity)
        faults = sc.message_faults if sc else []
        self.odom_link = Link("odometry", faults)
        self.ref_link = Link("command/trajectory", faults)
        self.tick = TickCache(round(NS_PER_S / cfg.position_rate))
        self.tick_ns: int | None = None
        self.ref_ns: int | None = None  # stamp of the last reference that arrived (good or not)
        self.ref_wait = InputWait(groups["failsafe"]["input_wait"])
        self.att_pub = self.counted_publisher(QuaternionStamped, "command/attitude", q)
        self.thrust_pub = self.counted_publisher(Vector3Stamped, "command/thrust", q)
        self.debug_pubs = {k: self.counted_publisher(Vector3Stamped, f"debug/position/{k}", q) for k in ("sliding_surface", "disturbance_estimate", "force")}
        self.declare_inputs(q, groups["inputs"])
        self.lockstep = lockstep
        self.create_subscription(Odometry, "odometry", self._on_odometry, q)
        self.create_subscription(MultiDOFJointTrajectory, "command/trajectory", self._on_reference, q)
        if lockstep:
            self.create_timer(0.05, self._check_wait, clock=Clock(clock_type=ClockType.STEADY_TIME))
        else:
            self.create_timer(1.0 / cfg.position_rate, self._on_timer)

    # --------------------------------------------------------------- inputs
    def _on_odometry(self, msg: Odometry) -> None:
        if not self.observers_matched():
            return  # lockstep start: the sim re-sends this tick until it is answered
        ns = from_msg_time(msg.header.stamp)
        if not self.stamp_ok("odometry", ns):
            return
        if self.accept("odometry", odometry_problem(msg, self.limits, WORLD_FRAME, BODY_FRAME)):
            p, v, _, _ = odometry_arrays(msg)
            self.odom_link.offer(ns, (p, v))
        if self.lockstep and self.tick.due(ns):  # a bad sample still marks the tick (the sim owns time)
            self.tick_ns = ns
            self._try()

    def _on_reference(self, msg: MultiDOFJointTrajectory) -> None:
        ns = from_msg_time(msg.header.stamp)
        if not self.stamp_ok("command/trajectory", ns):
            return
        if self.ref_ns is None or ns > self.ref_ns:
            self.ref_ns = ns
            if self.ref_wait.arrived():
                self.get_logger().info("references are back")
            if self.accept("command/trajectory", trajectory_problem(msg, self.limits, WORLD_FRAME)):
                self.ref_link.offer(ns, trajectory_reference(msg))
        if self.lockstep:
            self._try()

    # ----------------------------------------------------------------- ticks
    def _try(self) -> None:
        ns = self.tick_ns
        if ns is None or not self.tick.due(ns):
            return
        if self.ref_wait.blocks(self.ref_ns == ns):
            return  # wait for this tick's reference
        self._compute(ns)

    def _check_wait(self) -> None:
        """Lockstep: a reference that has not come for ``input_wait`` s of wall time is given up on."""
        if self.ref_wait.expired():
            self.get_logger().error(f"no reference for tick {self.tick_ns / NS_PER_S:.3f} s after {self.ref_wait.limit} s of wall time: going on without it")
            self._try()

    def _on_timer(self) -> None:
        now = self.get_clock().now().nanoseconds
        if self.ref_ns is not None and self.odom_link.latest(now) is not None:
            self._compute(now)

    # --------------------------------------------------------------- compute
    def _compute(self, ns: int) -> None:
        odo = self.odom_link.latest(ns)
        ref = self.ref_link.latest(ns)
        age = lambda x: np.inf if x is None else (ns - x[0]) / NS_PER_S  # noqa: E731
        before = self.failsafe.mode
        mode = self.failsafe.update(ns, age(odo), age(ref), None if odo is None else odo[1][0])
        if mode != before:
            text = f"failsafe: {before} -> {mode} at t={ns / NS_PER_S:.3f} s (odometry age {age(odo):.3f} s, reference age {age(ref):.3f} s)"
            if mode == NOMINAL:
                self.get_logger().info(text)
            else:
                self.get_logger().error(text)
        if mode == "odometry_lost":
            sp = self.failsafe.level()
            self.loop.force = np.zeros(3)
        else:
            p, v = odo[1]
            r = self.failsafe.hold if mode == "reference_lost" else shifted(ref[1], (odo[0] - ref[0]) / NS_PER_S)
            self.failsafe.last_yaw = r.yaw
            try:
                sp = self.loop.step(p, v, r)
            except FloatingPointError as exc:
                self.accept("odometry", f"control law failed ({exc})")
                sp = self.failsafe.level()
        q, th = setpoint_msgs(ns, sp)
        dbg = self.loop.law.debug()
        out = [(self.debug_pubs["force"], vector_msg(ns, WORLD_FRAME, self.loop.force))]
        # internals a law does not have (PID has no sliding surface) are not published as zeros
        out += [(self.debug_pubs[k], vector_msg(ns, WORLD_FRAME, dbg[k])) for k in ("sliding_surface", "disturbance_estimate") if k in dbg]
        out += [(self.att_pub, q), (self.thrust_pub, th)]
        ages = {"odometry age [s]": f"{age(odo):.3f}", "reference age [s]": f"{age(ref):.3f}"}
        lost = self.odom_link.dropped + self.ref_link.dropped
        self.tick.answer(ns, self.with_diagnostics(out, ns, mode, _LEVELS[mode][0], {**ages, "lost by message faults": lost}))


def main(argv: list[str] | None = None) -> int:
    """Console entry point ``position_node``."""
    return run_node(PositionNode, argv)


if __name__ == "__main__":
    sys.exit(main())
