"""attitude_node: command filter + attitude law + mixer, with input checks and a failsafe.

Subscribes ``odometry``, ``command/attitude`` and ``command/thrust``; publishes
``command/motor_speed`` (sensor_msgs/JointState, ``velocity`` = six rotor speeds in rad/s)
stamped with the tick it answers, ``debug/attitude/{sliding_surface,k1,k2,torque}`` plus
``debug/attitude/{euler,setpoint}`` (roll, pitch, yaw of the measurement and the setpoint, rad)
for plotting, and ``/diagnostics`` (input counters and failsafe mode).

Every input is checked (``hexrotor_control.graph.checks``); a bad message is dropped and counted.
The failsafe (:class:`~hexrotor_control.laws.failsafe.AttitudeFailsafe`) takes over when the
odometry or the setpoints are older than their timeouts. The rotor command is always six
finite speeds within the rotor range.

Lockstep: answers every odometry tick; on ticks of the position grid it first waits for
the setpoint stamped with the same tick, for at most ``failsafe.input_wait`` seconds of wall
time once setpoints have been flowing (a position node that died does not stall the graph;
the setpoint timeout then engages the failsafe). Wall clock: answers every odometry tick
with the latest setpoint, once the first setpoint is in (as in lockstep, the law and its
command filter start from the first real setpoint; the sim holds hover until then); a ROS
timer at ``attitude_rate`` computes on the clock only when odometry stops.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import QuaternionStamped, Vector3Stamped
from sensor_msgs.msg import JointState

from hexrotor_control.graph.checks import Link, attitude_setpoint_problem, safe_rotor_command, sample_age, thrust_problem
from hexrotor_control.graph.lockstep import InputWait, TickCache
from hexrotor_control.graph.messages import NS_PER_S, motor_bytes, vector_bytes
from hexrotor_control.graph.nodes.controller import ControllerNode
from hexrotor_control.graph.parameters import StartupError, declare, declare_groups
from hexrotor_control.graph.process import run_node
from hexrotor_control.graph.qos import BODY_FRAME, WORLD_FRAME, qos
from hexrotor_control.graph.series import attitude_value_arrays, from_msg_time, odometry_value_arrays, setpoint_from_msgs
from hexrotor_control.laws.failsafe import NOMINAL, AttitudeFailsafe
from hexrotor_control.laws.loops import AttitudeLoop, LoopConfig, attitude_groups, attitude_node_params, warm_up
from hexrotor_control.laws.params import ParameterError, ParamSpec, flatten, matching_preset
from hexrotor_sim.plant.vehicle import known_efficiency, nominal_airframe
from hexrotor_sim.scenarios.schema import ScenarioError, load

#: the node's parameters besides the loop's (:func:`~hexrotor_control.laws.loops.attitude_node_params`, read at start-up: a law registered later is a choice)
PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec("lockstep", True, description="answer odometry ticks instead of a timer"),
    ParamSpec(
        "scenario", "", description="scenario whose rotor faults the mixer is told of (oracle) and whose message faults act on the inputs (empty = none)"
    ),
)
_LEVELS = {NOMINAL: DiagnosticStatus.OK, "setpoint_lost": DiagnosticStatus.WARN, "odometry_lost": DiagnosticStatus.ERROR}


class AttitudeNode(ControllerNode):
    """Attitude controller node (see module docstring)."""

    def __init__(self, **kwargs) -> None:  # noqa: ANN003
        super().__init__("attitude_node", **kwargs)
        own = declare(self, (*attitude_node_params(), *PARAMS))
        groups = declare_groups(self, attitude_groups())
        lockstep = own.pop("lockstep")
        scenario = own.pop("scenario")
        try:
            self.scenario = load(scenario) if scenario else None
        except ScenarioError as exc:
            raise StartupError(f"parameter 'scenario': {exc}") from None
        self.efficiency: list[float] | None = None
        self.told_of_faults = self.scenario is not None and self.scenario.allocation.reallocate and bool(self.scenario.faults)
        q = qos(lockstep)
        try:
            cfg = LoopConfig.from_trees(None, {**own, **groups})
        except (ParameterError, ValueError) as exc:
            raise StartupError(str(exc)) from None
        self.loop = AttitudeLoop(cfg, nominal_airframe())
        af = self.airframe = self.loop.airframe  # with the node's rotor_speed_max
        warm_up(AttitudeLoop, cfg, nominal_airframe())
        self.failsafe = AttitudeFailsafe(groups["failsafe"], af.mass, af.gravity, af.thrust_coefficient, af.rotor_speed_max)
        self.tilt_max = np.radians(groups["failsafe"]["setpoint_tilt_max_deg"])
        faults = self.scenario.message_faults if self.scenario else []
        self.odom_link = Link("odometry", faults)
        self.sp_link = Link("command/attitude", faults, also=("command/thrust",))
        self.tick = TickCache(round(NS_PER_S / cfg.attitude_rate))
        self.setpoint_period_ns = round(NS_PER_S / cfg.attitude["position_rate"])
        self.lockstep = lockstep
        self.att: tuple[int, QuaternionStamped] | None = None
        self.thrust: tuple[int, Vector3Stamped] | None = None
        self.setpoint_ns: int | None = None  # stamp of the last setpoint pair that arrived (good or not)
        self.applied_ns: int | None = None  # stamp of the setpoint the loop holds
        self.wait = InputWait(groups["failsafe"]["input_wait"])
        self.waits_for = "setpoint"
        self.last_command = [float(af.hover_speed)] * 6
        self.motor_pub = self.counted_publisher(JointState, "command/motor_speed", q)
        self.debug_pubs = {
            k: self.counted_publisher(Vector3Stamped, f"debug/attitude/{k}", q) for k in ("sliding_surface", "k1", "k2", "torque", "euler", "setpoint")
        }
        # the law's internals published per tick (PID has no sliding surface: not published as zeros), each an array attribute of the law
        self.law_debug = tuple(k for k in ("sliding_surface", "k1", "k2") if k in self.loop.law.debug())
        self.declare_inputs(q, groups["inputs"])
        self.subscribe_odometry(q)
        setpoints = ("position_node", "trajectory_node")  # (the trajectory node's in an attitude-only scenario)
        self.guarded_subscription(QuaternionStamped, "command/attitude", self._on_attitude, q, setpoints)
        self.guarded_subscription(Vector3Stamped, "command/thrust", self._on_thrust, q, setpoints)
        self.odometry_timeout = groups["failsafe"]["odometry_timeout"]
        self.start_ticks(cfg.attitude_rate)
        law = cfg.attitude["controller"]
        preset = matching_preset("attitude_node", flatten({**own, **groups}))
        self.announce(
            f"attitude law {law} ({preset} preset), {cfg.attitude_rate:g} Hz, setpoints at {cfg.attitude['position_rate']:g} Hz, {self.time_mode()};"
            f" scenario {scenario or '(none)'}"
        )

    # --------------------------------------------------------------- inputs
    def tick_ready(self, ns: int) -> bool:
        """Off the position grid any tick is ready; on it, the setpoint stamped ``ns`` must be in."""
        return ns % self.setpoint_period_ns != 0 or self.setpoint_ns == ns

    def input_seen(self) -> bool:
        """True once a setpoint pair has arrived."""
        return self.setpoint_ns is not None

    def _on_attitude(self, msg: QuaternionStamped) -> None:
        ns = from_msg_time(msg.header.stamp)
        if self.stamp_ok("command/attitude", ns):
            self.att = (ns, msg)
            self._take_setpoint()

    def _on_thrust(self, msg: Vector3Stamped) -> None:
        ns = from_msg_time(msg.header.stamp)
        if self.stamp_ok("command/thrust", ns):
            self.thrust = (ns, msg)
            self._take_setpoint()

    def _take_setpoint(self) -> None:
        """A setpoint pair is in once both halves with the same stamp have arrived."""
        if self.att is None or self.thrust is None or self.att[0] != self.thrust[0]:
            return
        ns = self.att[0]
        if self.setpoint_ns is not None and ns <= self.setpoint_ns:
            return
        self.setpoint_ns = ns
        if self.wait.arrived():
            self.get_logger().info("setpoints are back")
        good = self.accept("command/attitude", attitude_setpoint_problem(self.att[1], self.limits, WORLD_FRAME, self.tilt_max))
        good = self.accept("command/thrust", thrust_problem(self.thrust[1], BODY_FRAME, self.airframe.max_thrust)) and good
        if good:
            self.sp_link.offer(ns, setpoint_from_msgs(self.att[1], self.thrust[1]))
        if self.lockstep:
            self._try()

    # --------------------------------------------------------------- compute
    def _compute(self, ns: int) -> None:
        odo = self.odom_link.latest(ns)
        sp = self.sp_link.latest(ns)
        odo_age, sp_age = sample_age(odo, ns), sample_age(sp, ns)  # (the links' ages, from the samples in hand)
        if sp is not None:
            self.failsafe.last_good = sp[1]
        before = self.failsafe.mode
        mode = self.failsafe.update(ns, odo_age, sp_age)
        if mode != before:
            self.log_mode(before, mode, ns, {"odometry": odo_age, "setpoint": sp_age})
            self.applied_ns = None
        if mode == "odometry_lost":
            eta = np.zeros(3) if odo is None else attitude_value_arrays(odo[1])[0]
            cmd = self.failsafe.open_loop(ns)
            self.loop.torque = np.zeros(3)
        else:
            eta, w = attitude_value_arrays(odo[1])
            if mode == "setpoint_lost":
                self.loop.set_setpoint(self.failsafe.setpoint(ns, eta, float(odometry_value_arrays(odo[1])[1][2])))
            elif sp is not None and sp[0] != self.applied_ns:
                self.loop.set_setpoint(sp[1])
                self.applied_ns = sp[0]
            self._update_efficiency(ns)
            try:
                cmd = self.loop.step(eta, w)
            except FloatingPointError as exc:
                self.accept("odometry", f"control law failed ({exc})")
                cmd = self.last_command
        safe = safe_rotor_command(cmd, self.airframe.rotor_speed_max)
        cmd = self.last_command if safe is None else safe
        self.last_command = cmd
        self._publish(ns, eta, cmd, mode)

    def _update_efficiency(self, ns: int) -> None:
        if not self.told_of_faults:
            return  # (known_efficiency would say None at every tick)
        eff = known_efficiency(self.scenario, ns / NS_PER_S)
        if eff is not None and eff != self.efficiency:
            self.loop.mixer.set_efficiency(eff)
            self.efficiency = eff
            self.get_logger().warning(f"rotor efficiencies now {eff}: re-allocating")

    def diagnostic_values(self, ns: int) -> dict[str, object]:
        """Input ages and samples lost to message faults."""
        lost = self.odom_link.dropped + self.sp_link.dropped
        return {"odometry age [s]": f"{self.odom_link.age(ns):.3f}", "setpoint age [s]": f"{self.sp_link.age(ns):.3f}", "lost by message faults": lost}

    def _publish(self, ns: int, eta: np.ndarray, cmd: np.ndarray, mode: str) -> None:
        self.tick.answer(ns, self.with_diagnostics(self._answer(ns, eta, cmd), ns, mode, _LEVELS[mode]))

    def _answer(self, ns: int, eta: np.ndarray, cmd: list[float]) -> Iterator[tuple[object, bytes]]:
        """The tick's messages, the rotor command first and out before the telemetry is packed: the sim waits for it, the plots do not."""
        yield self.motor_pub, motor_bytes(ns, cmd)
        sp = self.loop.setpoint
        yield self.debug_pubs["torque"], vector_bytes(ns, BODY_FRAME, self.loop.torque.tolist())
        yield self.debug_pubs["euler"], vector_bytes(ns, WORLD_FRAME, eta.tolist())
        yield self.debug_pubs["setpoint"], vector_bytes(ns, WORLD_FRAME, (sp.roll, sp.pitch, sp.yaw))
        law = self.loop.law
        for k in self.law_debug:  # the law's own arrays, packed at once (its debug() copies them, for keeping)
            yield self.debug_pubs[k], vector_bytes(ns, BODY_FRAME, getattr(law, k).tolist())


def main(argv: list[str] | None = None) -> int:
    """Console entry point ``attitude_node``."""
    return run_node(AttitudeNode, argv)


if __name__ == "__main__":
    sys.exit(main())
