"""position_node: position law + attitude calculation, with input checks and a failsafe.

Subscribes ``odometry`` and ``command/trajectory``; publishes ``command/attitude``
(geometry_msgs/QuaternionStamped) and ``command/thrust`` (geometry_msgs/Vector3Stamped,
z = collective thrust in N), stamped with the tick they answer, the law's internals on
``debug/position/{sliding_surface,disturbance_estimate,force}`` (Vector3Stamped) and
``/diagnostics`` (input counters and failsafe mode).

Every input is checked (``hexrotor_control.graph.checks``); a bad message is dropped and counted.
The failsafe (:class:`~hexrotor_control.laws.failsafe.PositionFailsafe`) holds the position where
the reference was lost, or sends a level hover setpoint when the odometry is stale.

Lockstep: computes when the odometry and the reference stamped with the same position
tick are both in (once references have been flowing, a missing one is waited for at most
``failsafe.input_wait`` seconds of wall time). Wall clock: computes on each odometry
sample of the position grid with the latest reference, once one has arrived (a ROS timer
at ``position_rate`` computes on the clock only when odometry stops). The reference is shifted to the odometry sample's stamp with its
own velocity and acceleration (second order), so a reference up to a period older does not
show up as a tracking error.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import QuaternionStamped, Vector3Stamped
from trajectory_msgs.msg import MultiDOFJointTrajectory

from hexrotor_control.graph.checks import Link, sample_age, trajectory_problem
from hexrotor_control.graph.lockstep import InputWait, TickCache
from hexrotor_control.graph.messages import NS_PER_S, setpoint_bytes, vector_bytes
from hexrotor_control.graph.nodes.controller import ControllerNode
from hexrotor_control.graph.parameters import StartupError, declare, declare_groups
from hexrotor_control.graph.process import run_node
from hexrotor_control.graph.qos import WORLD_FRAME, qos
from hexrotor_control.graph.series import from_msg_time, odometry_value_arrays, trajectory_reference
from hexrotor_control.laws.failsafe import NOMINAL, PositionFailsafe
from hexrotor_control.laws.loops import LoopConfig, PositionLoop, position_groups, position_node_params, warm_up
from hexrotor_control.laws.params import ParameterError, ParamSpec, flatten, matching_preset
from hexrotor_control.laws.types import AttitudeSetpoint, PositionReference
from hexrotor_sim.plant.vehicle import nominal_airframe
from hexrotor_sim.scenarios.schema import ScenarioError, load

#: the node's parameters besides the loop's (:func:`~hexrotor_control.laws.loops.position_node_params`, read at start-up: a law registered later is a choice)
PARAMS: tuple[ParamSpec, ...] = (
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


class PositionNode(ControllerNode):
    """Position controller node (see module docstring)."""

    def __init__(self, **kwargs) -> None:  # noqa: ANN003
        super().__init__("position_node", **kwargs)
        own = declare(self, (*position_node_params(), *PARAMS))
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
        warm_up(PositionLoop, cfg, af)
        self.failsafe = PositionFailsafe(groups["failsafe"], af.mass, af.gravity)
        faults = sc.message_faults if sc else []
        self.odom_link = Link("odometry", faults)
        self.ref_link = Link("command/trajectory", faults)
        self.tick = TickCache(round(NS_PER_S / cfg.position_rate))
        self.ref_ns: int | None = None  # stamp of the last reference that arrived (good or not)
        self.wait = InputWait(groups["failsafe"]["input_wait"])
        self.waits_for = "reference"
        self.att_pub = self.counted_publisher(QuaternionStamped, "command/attitude", q)
        self.thrust_pub = self.counted_publisher(Vector3Stamped, "command/thrust", q)
        self.debug_pubs = {k: self.counted_publisher(Vector3Stamped, f"debug/position/{k}", q) for k in ("sliding_surface", "disturbance_estimate", "force")}
        # the law's internals published per tick (PID has no sliding surface: not published as zeros), each an array attribute of the law
        self.law_debug = tuple(k for k in ("sliding_surface", "disturbance_estimate") if k in self.loop.law.debug())
        self.declare_inputs(q, groups["inputs"])
        self.lockstep = lockstep
        self.subscribe_odometry(q)
        self.guarded_subscription(MultiDOFJointTrajectory, "command/trajectory", self._on_reference, q, ("trajectory_node",))
        self.odometry_timeout = groups["failsafe"]["odometry_timeout"]
        self.start_ticks(cfg.position_rate)
        law = cfg.position["controller"]
        preset = matching_preset("position_node", flatten({**own, **groups}))
        self.announce(f"position law {law} ({preset} preset), {cfg.position_rate:g} Hz, {self.time_mode()}; scenario {scenario or '(none)'}")

    # --------------------------------------------------------------- inputs
    def tick_ready(self, ns: int) -> bool:
        """The reference stamped ``ns`` is in."""
        return self.ref_ns == ns

    def input_seen(self) -> bool:
        """True once a reference has arrived."""
        return self.ref_ns is not None

    def _on_reference(self, msg: MultiDOFJointTrajectory) -> None:
        ns = from_msg_time(msg.header.stamp)
        if not self.stamp_ok("command/trajectory", ns):
            return
        if self.ref_ns is None or ns > self.ref_ns:
            self.ref_ns = ns
            if self.wait.arrived():
                self.get_logger().info("references are back")
            if self.accept("command/trajectory", trajectory_problem(msg, self.limits, WORLD_FRAME)):
                self.ref_link.offer(ns, trajectory_reference(msg))
        if self.lockstep:
            self._try()

    # --------------------------------------------------------------- compute
    def _compute(self, ns: int) -> None:
        odo = self.odom_link.latest(ns)
        ref = self.ref_link.latest(ns)
        odo_age, ref_age = sample_age(odo, ns), sample_age(ref, ns)  # (the links' ages, from the samples in hand)
        p = v = None
        if odo is not None:  # converted here, at the position rate, not for every odometry sample
            p, v, _, _ = odometry_value_arrays(odo[1])
        before = self.failsafe.mode
        mode = self.failsafe.update(ns, odo_age, ref_age, p)
        if mode != before:
            self.log_mode(before, mode, ns, {"odometry": odo_age, "reference": ref_age})
        if mode == "odometry_lost":
            sp = self.failsafe.level()
            self.loop.force = np.zeros(3)
        else:
            r = self.failsafe.hold if mode == "reference_lost" else shifted(ref[1], (odo[0] - ref[0]) / NS_PER_S)
            self.failsafe.last_yaw = r.yaw
            try:
                sp = self.loop.step(p, v, r)
            except FloatingPointError as exc:
                self.accept("odometry", f"control law failed ({exc})")
                sp = self.failsafe.level()
        self.tick.answer(ns, self.with_diagnostics(self._answer(ns, sp), ns, mode, _LEVELS[mode]))

    def _answer(self, ns: int, sp: AttitudeSetpoint) -> Iterator[tuple[object, bytes]]:
        """The tick's messages, the setpoint first and out before the telemetry is packed."""
        q, th = setpoint_bytes(ns, sp)
        yield self.att_pub, q
        yield self.thrust_pub, th
        yield self.debug_pubs["force"], vector_bytes(ns, WORLD_FRAME, self.loop.force.tolist())
        law = self.loop.law
        for k in self.law_debug:  # the law's own arrays, packed at once (its debug() copies them, for keeping)
            yield self.debug_pubs[k], vector_bytes(ns, WORLD_FRAME, getattr(law, k).tolist())

    def diagnostic_values(self, ns: int) -> dict[str, object]:
        """Input ages and samples lost to message faults."""
        lost = self.odom_link.dropped + self.ref_link.dropped
        return {"odometry age [s]": f"{self.odom_link.age(ns):.3f}", "reference age [s]": f"{self.ref_link.age(ns):.3f}", "lost by message faults": lost}


def main(argv: list[str] | None = None) -> int:
    """Console entry point ``position_node``."""
    return run_node(PositionNode, argv)


if __name__ == "__main__":
    sys.exit(main())
