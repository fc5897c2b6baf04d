"""sim_node: the plant. Publishes ``odometry`` and ``/clock``, takes ``command/motor_speed``.

Lockstep (default): the node owns time. At tick ``k`` it publishes ``/clock`` and the
odometry stamped ``t_k``, then waits for the motor command stamped ``t_k``; when it
arrives, it integrates the plant over the tick and moves on. While waiting it re-sends the
current tick every ``resend_period`` seconds of wall time, so nodes that start late catch
up and no start-up order is needed. At the end of the scenario the node exits with code 0;
if the vehicle diverges it stops there and exits with code 3: on the ROS-free runner's rule
(:func:`~hexrotor_sim.plant.health.health`: a non-finite state, farther than
``divergence_error`` from the scenario's reference at the last position tick, or upside down),
in the runner's words.

A scenario's ``plant.model`` selects the plant (:mod:`hexrotor_sim.plant.section_models`); the
ideal-attitude point mass also takes ``command/attitude`` + ``command/thrust`` and, in
lockstep, integrates a position tick once that tick's setpoint pair is in as well.

Wall clock (``lockstep:=false``): the same start as lockstep (tick 0, re-sent until its
command arrives); from then on a steady wall timer publishes a tick every period (at
``real_time_factor`` times real time), odometry first and then ``/clock``: the odometry is
the controllers' deadline. The plant integrates a tick as soon as that tick's command
arrives, so the timer only publishes. A command that has not arrived when the timer fires
is waited for up to ``command_grace`` periods (the tick's odometry goes out when it comes,
that much late; counted with the wait); one later than that is late (counted), and the
plant integrates the tick with the last command held, as an ESC holds its last command.
"""

from __future__ import annotations

import math
import sys
import time

import numpy as np
from geometry_msgs.msg import QuaternionStamped, Vector3Stamped
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import JointState
from std_msgs.msg import Header

from hexrotor_control.graph.cdr import read_joint_velocity
from hexrotor_control.graph.checks import Link, rotor_speeds_problem
from hexrotor_control.graph.messages import odometry_bytes, to_msg_time
from hexrotor_control.graph.node import GraphNode
from hexrotor_control.graph.parameters import StartupError, declare
from hexrotor_control.graph.process import run_node
from hexrotor_control.graph.qos import LATCHED_QOS, READY_TOPIC, qos
from hexrotor_control.graph.series import from_msg_time
from hexrotor_control.graph.timing import Histogram
from hexrotor_control.laws.loops import RATE_PARAMS, check_rates
from hexrotor_control.laws.params import ParamSpec
from hexrotor_sim.plant.health import DIVERGENCE_ERROR
from hexrotor_sim.plant.section_models import warm_up as warm_up_model
from hexrotor_sim.plant.vehicle import SimulatedVehicle, warm_up_plant
from hexrotor_sim.scenarios.schema import ScenarioError, load

PARAMS: tuple[ParamSpec, ...] = (
    *RATE_PARAMS,
    ParamSpec("scenario", "helix", description="shipped scenario name or path to a scenario YAML"),
    ParamSpec("lockstep", True, description="advance only when the tick's motor command has arrived (deterministic)"),
    ParamSpec("plant_dt", 1e-3, 1e-5, 4e-3, "s", "fixed RK4 step of the plant"),
    ParamSpec("publish_clock", True, description="publish /clock (one clock source per graph)"),
    ParamSpec("resend_period", 0.5, 0.01, 60.0, "s", "lockstep: wall time between re-sends of the current tick while waiting"),
    ParamSpec("real_time_factor", 1.0, 0.01, 100.0, "", "wall-clock mode: simulated seconds per wall second"),
    ParamSpec("command_grace", 0.5, 0.0, 0.7, "", "wall-clock mode: periods a tick waits past its timer for a late command before the plant holds the last"),
    ParamSpec("exit_at_end", True, description="exit (code 0) when the scenario's duration is reached"),
    ParamSpec("min_subscribers", 0, 0, 1000, "", "lockstep: wait for this many odometry subscribers before tick 0"),
    ParamSpec("divergence_error", DIVERGENCE_ERROR, 0.01, 1e9, "m", "end the flight as diverged beyond this position error from the scenario's reference"),
)


#: Wall clock: how early (in periods) a timer firing may come and still count for its tick.
DUE_EARLY = 0.25


def due_tick(elapsed: float, period: float) -> int:
    """The tick a wall-clock timer firing ``elapsed`` s of sim time after the start is for.

    The timer fires at start + n periods. A firing counts for its own tick from a quarter
    period early to three quarters late, so neither a firing slightly early nor one held up
    by a stalled process makes two ticks back to back (the second before its command could
    arrive). Only a whole tick of lag is caught up, so sim time stays within one period of
    real time.
    """
    return math.floor(elapsed / period + DUE_EARLY)


class SimNode(GraphNode):
    """The plant as a ROS node (see module docstring)."""

    def __init__(self, **kwargs) -> None:  # noqa: ANN003
        super().__init__("sim_node", **kwargs)
        p = declare(self, PARAMS)
        try:
            sc = load(p["scenario"])
        except ScenarioError as exc:
            raise StartupError(f"parameter 'scenario': {exc}") from None
        self.vehicle = SimulatedVehicle(sc, p["attitude_rate"], p["plant_dt"], p["divergence_error"])
        # the health check's reference, as the runner takes it: the scenario's position at the last position tick
        self._reference = None if sc.is_attitude_only else sc.compile().position
        try:
            self._ref_every = check_rates(p["position_rate"], p["attitude_rate"])
        except ValueError as exc:
            raise StartupError(str(exc)) from None
        self._ref_position: list[float] | None = None
        warm_up_plant()  # load the compiled kernels now, not in the middle of the first tick
        warm_up_model(sc.plant.model)
        self.lockstep = p["lockstep"]
        self.min_subscribers = p["min_subscribers"]
        self.ready_observers: set[str] = set()
        self.create_subscription(Header, READY_TOPIC, lambda m: self.ready_observers.add(m.frame_id), LATCHED_QOS)
        q = qos(self.lockstep)
        self.exit_at_end = p["exit_at_end"]
        self.finished = False
        self.exit_code: int | None = None  # set when the run is over and the process should end
        self.failure: str | None = None
        self.odom_pub = self.counted_publisher(Odometry, "odometry", q)
        self._fill_odometry()
        self.published_ns = 0  # stamp of the last tick published (the vehicle may be a tick ahead on the wall clock)
        self.clock_pub = self.counted_publisher(ClockMsg, "/clock", q) if p["publish_clock"] else None
        self.declare_inputs(q)
        self.command_link = Link("command/motor_speed", sc.message_faults)
        self.guarded_subscription(JointState, "command/motor_speed", self._on_command_data, q, ("attitude_node",), raw=True)
        # a plant model that takes the attitude setpoint (the ideal-attitude point mass) hears the position node too
        self.takes_setpoint = self.vehicle.uses_attitude_command
        self.setpoint_period_ns = round(1e9 / p["position_rate"])
        self._sp_parts: dict[str, tuple[int, object]] = {}
        self.setpoint_ns: int | None = None  # stamp of the setpoint pair the plant holds
        self._held: tuple[tuple[float, float, float, float], float] | None = None
        self._commanded_ns: int | None = None  # lockstep: the tick whose rotor command is in
        if self.takes_setpoint:
            self.guarded_subscription(QuaternionStamped, "command/attitude", lambda m: self._on_setpoint_part("attitude", m), q, ("position_node",))
            self.guarded_subscription(Vector3Stamped, "command/thrust", lambda m: self._on_setpoint_part("thrust", m), q, ("position_node",))
        self.resends = 0
        self.latency = Histogram()  # odometry published -> the tick's command received, wall time
        self.late_commands = 0  # wall clock: ticks integrated before their own command had arrived
        self.waits = Histogram()  # wall clock: timer firing -> a late command that came within the grace
        self.timer_late = Histogram()  # wall clock: a tick's deadline -> its timer callback (how late the process woke)
        self._waiting: int | None = None  # wall clock: when the timer found the tick out unanswered (perf_counter ns)
        self._t_pub = 0
        self._t_first: int | None = None  # the first command (tick 0's) arrived
        self._answered: int | None = None
        self.wall_s = self.steady_s = float("nan")
        self.tick0_at = self.end_at = float("nan")  # time.monotonic() (one clock for every process) at tick 0 out and at the end
        self._steady = Clock(clock_type=ClockType.STEADY_TIME)
        self._resend_period = p["resend_period"]
        self.started = False
        self.running = False  # wall clock: time runs from the first command (for tick 0) on
        self._rtf = p["real_time_factor"]
        self._last_send = time.monotonic()
        self._start_timer = self.create_timer(0.01, self._start, clock=self._steady)
        if self.lockstep:
            self.create_timer(self._resend_period, self._resend, clock=self._steady)
        else:
            self._resend_period = 0.05  # tick 0 only, until the first command
            self._resend_timer = self.create_timer(self._resend_period, self._resend, clock=self._steady)
            self._tick_timer = self.create_timer(self.vehicle.period / self._rtf, self._wall_tick, clock=self._steady)
            self._grace = p["command_grace"] * self.vehicle.period / self._rtf
            self._grace_timer = self.create_timer(max(self._grace, 1e-6), self._grace_over, clock=self._steady)
            self._grace_timer.cancel()  # armed when a tick's command is late
        mode = "lockstep (a tick when the last is answered)" if self.lockstep else f"wall clock at {self._rtf:g}x real time"
        clock = "publishes /clock" if self.clock_pub is not None else "no /clock"
        self.announce(f"scenario '{sc.name}' ({sc.duration:g} s): plant RK4 at {p['plant_dt'] * 1e3:g} ms, ticks at {p['attitude_rate']:g} Hz, {mode}, {clock}")

    def waiting_for(self) -> str:
        """Before tick 0: the subscribers and observers it waits for."""
        subs = self.odom_pub.get_subscription_count()
        return f"waiting for {self.min_subscribers} subscribers on odometry ({subs} matched) and {self.observers} observers ({len(self.ready_observers)} ready)"

    def now_ns(self) -> int | None:
        """The sim owns time: its clock is the last tick it published."""
        return self.published_ns

    def diagnostic_values(self, ns: int) -> dict[str, object]:
        """Rotor commands lost to message faults."""
        return {"lost by message faults": self.command_link.dropped}

    def timing(self) -> dict[str, object]:
        """Per-tick latency (odometry out -> command in), waits for and late commands, simulated and wall time.

        ``steady_s`` is the wall time from the first command (tick 0 answered: every node is
        up) to the end, over ``steady_ticks`` ticks: the step rate without start-up.
        """
        v = self.vehicle
        return {
            "latency": self.latency.summary(),
            "late_commands": self.late_commands,
            "waited_ticks": self.waits.n,
            "timer_late": self.timer_late.summary(),
            "wait": self.waits.summary(),
            "ticks": v.tick,
            "sim_s": v.t,
            "wall_s": self.wall_s,
            "steady_ticks": max(v.tick - 1, 0),
            "steady_s": self.steady_s,
            "resends": self.resends,
            "tick0_at": self.tick0_at,
            "end_at": self.end_at,
        }

    # ---------------------------------------------------------------- publish
    def _fill_odometry(self) -> None:
        """The current tick's odometry sample, as the bytes the next publish (and any re-send) sends."""
        v = self.vehicle
        p, vel, q, w = v.measure_values()  # Python floats: cheaper arithmetic and packing than numpy scalars
        self._odom_data = odometry_bytes(v.stamp_ns, p, vel, q, w)

    def _publish_clock(self, ns: int) -> None:
        if self.clock_pub is not None:
            self.clock_pub.publish(ClockMsg(clock=to_msg_time(ns)))

    def _publish_tick(self, count: bool = True) -> None:
        ns = self.published_ns = self.vehicle.stamp_ns
        if self.lockstep:  # lockstep: the nodes' clocks move before the tick's odometry arrives
            self._publish_clock(ns)
        self._t_pub = time.perf_counter_ns()
        self.odom_pub.publish(self._odom_data)
        if not self.lockstep:  # wall clock: the odometry is the deadline, the clock follows it
            self._publish_clock(ns)
        if count:
            diag = self.diagnostics(ns, "running")
            if diag is not None:
                self.diag_pub.publish(diag)
        self._last_send = time.monotonic()

    def _start(self) -> None:
        """Publish tick 0 once the expected subscribers have matched and observers are ready.

        In both time modes. On the wall clock, tick 0 is then re-sent (as in lockstep) until
        its command arrives, and real time runs from there: time starting before the whole
        chain answers would fly the vehicle open-loop for however long the nodes take.
        """
        if self.started or len(self.ready_observers) < self.observers:
            return
        if not self.observers_matched({self.odom_pub.topic_name: self.min_subscribers}):
            return
        self.started = True
        self._start_timer.cancel()  # 100 wake-ups a second less for the rest of the run
        self.wall_start = self.tick0_at = time.monotonic()
        self._publish_tick()
        self.get_logger().info(f"every subscriber and observer matched: tick 0 published, flying '{self.vehicle.scenario.name}'")

    def _resend(self) -> None:
        """The tick has waited a while (lockstep; on the wall clock only tick 0); send it again (same sample, same stamp)."""
        if self.running:
            return
        if self.started and not self.finished and time.monotonic() - self._last_send >= 0.5 * self._resend_period:
            self.resends += 1
            self._publish_tick(count=False)

    # ---------------------------------------------------------------- advance
    def _integrate(self, command: np.ndarray) -> bool:
        """Hold ``command`` over the current tick and step to the next (its odometry filled in); False when the run ends there."""
        v = self.vehicle
        t = v.t
        if self._reference is not None and v.tick % self._ref_every == 0:
            self._ref_position = self._reference(t, 0)  # what ScenarioReference(t).position is in the runner
        v.apply(command, self._held)
        reason = v.health(self._ref_position)
        if reason:  # a run that diverges ends with a clear status (the runner's, at the tick it flew), never with NaN on the wire
            self.failure = f"diverged at t={t:.3f} s: {reason}"
            self.get_logger().error(self.failure)
            self._finish()
            return False
        if v.done:
            self._finish()
            return False
        self._fill_odometry()
        return True

    def _advance(self, command: np.ndarray) -> None:
        if self._integrate(command):
            self._publish_tick()

    def _on_command_data(self, data: bytes) -> None:
        sample = self.decoded("command/motor_speed", read_joint_velocity, data)
        if sample is not None:
            self._on_command_sample(*sample)

    def _on_command(self, msg: JointState) -> None:
        """A JointState message object (tools, tests): the same path as the bytes."""
        self._on_command_sample(from_msg_time(msg.header.stamp), list(msg.velocity))

    def _on_command_sample(self, ns: int, velocity: list[float]) -> None:
        """A rotor command: checked, passed through the scenario's message faults, clamped by the plant.

        A bad or lost command leaves the previous one applied (what an ESC does); in lockstep
        it still completes its tick, so a controller's garbage cannot stall the simulation.
        """
        if self.finished:
            return
        first = ns == self.published_ns and ns != self._answered  # first answer to the tick out (tick 0: start-up, not timed)
        if first:
            now = time.perf_counter_ns()
            if self._t_first is None:
                self._t_first = now
            else:
                self.latency.add(now - self._t_pub)
            self._answered = ns
        if not self.stamp_ok("command/motor_speed", ns):
            return
        if self.accept("command/motor_speed", rotor_speeds_problem(velocity)):
            self.command_link.offer(ns, np.array(velocity))
        if self.lockstep:
            if ns == self.vehicle.stamp_ns:  # (an earlier stamp answers a re-sent tick)
                self._commanded_ns = ns
                self._lockstep_advance()
            return
        if not first:
            return
        if not self.running:
            self.running = True  # tick 0 answered: real time starts now, on the tick timer's phase
            self.wall_start = time.monotonic()
            self._tick_timer.reset()
            self._resend_timer.cancel()  # only tick 0 is ever re-sent
        if not self._integrate(self._command()):  # ahead of the timer, which then only publishes
            return
        if self._waiting is not None:  # the timer has been and gone: this tick's odometry goes out now
            self.waits.add(time.perf_counter_ns() - self._waiting)
            self._waiting = None
            self._grace_timer.cancel()
            self._catch_up(hold=False)

    def _lockstep_advance(self) -> None:
        """Integrate the tick once its rotor command is in and, for a plant that takes it, the setpoint of a position tick too."""
        ns = self.vehicle.stamp_ns
        if self._commanded_ns != ns:
            return
        if self.takes_setpoint and ns % self.setpoint_period_ns == 0 and self.setpoint_ns != ns:
            return  # the position node's answer to this tick is still on its way
        self._advance(self._command())

    def _on_setpoint_part(self, part: str, msg: QuaternionStamped | Vector3Stamped) -> None:
        """Half of a setpoint pair (``command/attitude`` + ``command/thrust``); the plant holds a pair once both halves of one stamp are in."""
        ns = from_msg_time(msg.header.stamp)
        if self.finished or (self.setpoint_ns is not None and ns <= self.setpoint_ns):
            return  # (a re-sent tick's answer, or one the plant already holds)
        self._sp_parts[part] = (ns, msg)
        att, thr = self._sp_parts.get("attitude"), self._sp_parts.get("thrust")
        if att is None or thr is None or att[0] != thr[0]:
            return
        o = att[1].quaternion
        held = ((o.x, o.y, o.z, o.w), thr[1].vector.z)
        if not all(map(math.isfinite, (*held[0], held[1]))):
            self.accept("command/attitude", "non-finite setpoint")
            return
        self.setpoint_ns, self._held = ns, held
        if self.lockstep:
            self._lockstep_advance()

    def _command(self) -> np.ndarray:
        """The command the plant holds now: the newest one the link lets through, else the last applied."""
        latest = self.command_link.latest(self.vehicle.stamp_ns)
        return np.array(self.vehicle.plant.command) if latest is None else latest[1]

    def _wall_tick(self) -> None:
        if self.finished or not self.running or self._waiting is not None:
            return  # (a tick waiting for its command goes out when it comes, or when the grace is over)
        deadline = (self.published_ns // self.vehicle.period_ns + 1) * self.vehicle.period / self._rtf
        self.timer_late.add(int((time.monotonic() - self.wall_start - deadline) * 1e9))
        self._catch_up(hold=False)

    def _grace_over(self) -> None:
        self._grace_timer.cancel()
        if self._waiting is None or self.finished:
            return
        self._waiting = None
        self._catch_up(hold=True)

    def _catch_up(self, hold: bool) -> None:
        """Publish every tick due by now; a tick whose command has not arrived waits for it (``hold``: no longer, integrate with the one held)."""
        v = self.vehicle
        due = due_tick((time.monotonic() - self.wall_start) * self._rtf, v.period) * v.period_ns
        while self.published_ns < due and not self.finished:
            if v.stamp_ns == self.published_ns:  # the command of the tick out has not arrived
                if not hold and self._grace > 0.0:
                    self._waiting = time.perf_counter_ns()
                    self._grace_timer.reset()
                    return
                self.late_commands += 1
                if not self._integrate(self._command()):
                    return
            hold = False
            self._publish_tick()

    def _finish(self) -> None:
        self.finished = True
        self.end_at = time.monotonic()
        wall = self.wall_s = self.end_at - self.wall_start
        self.steady_s = (time.perf_counter_ns() - self._t_first) / 1e9 if self._t_first is not None else float("nan")
        v = self.vehicle
        self.get_logger().info(f"scenario '{v.scenario.name}' complete: {v.t:.3f} s simulated in {wall:.3f} s of wall time ({v.t / wall:.2f}x real time)")
        if self.exit_at_end:
            self.exit_code = 3 if self.failure else 0  # the process's spin loop stops on it (run_node)


def main(argv: list[str] | None = None) -> int:
    """Console entry point ``sim_node``."""
    return run_node(SimNode, argv)


if __name__ == "__main__":
    sys.exit(main())
