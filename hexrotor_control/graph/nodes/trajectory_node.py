"""trajectory_node: plays the scenario's reference on ``command/trajectory``; flies to goals on ``command/pose``.

For a position scenario it publishes a one-point trajectory_msgs/MultiDOFJointTrajectory
(pose, velocity, acceleration) at the position rate. For an attitude-only scenario it
publishes the attitude setpoint and held thrust directly (``command/attitude``,
``command/thrust``). A geometry_msgs/PoseStamped on ``command/pose`` starts a
minimum-jerk move from the current reference to that pose, which is then held.

Answers the odometry ticks on the position grid, in lockstep and on the wall clock alike.
"""

from __future__ import annotations

import sys

import numpy as np
from geometry_msgs.msg import PoseStamped, QuaternionStamped, Vector3Stamped
from nav_msgs.msg import Odometry, Path
from trajectory_msgs.msg import MultiDOFJointTrajectory

from hexrotor_control.graph.cdr import stamp_ns
from hexrotor_control.graph.checks import pose_problem
from hexrotor_control.graph.lockstep import TickCache
from hexrotor_control.graph.messages import NS_PER_S, setpoint_bytes, to_msg_time, trajectory_msg
from hexrotor_control.graph.node import GraphNode
from hexrotor_control.graph.parameters import StartupError, declare
from hexrotor_control.graph.process import run_node
from hexrotor_control.graph.qos import LATCHED_QOS, WORLD_FRAME, qos
from hexrotor_control.graph.series import from_msg_time
from hexrotor_control.laws.loops import RATE_PARAMS
from hexrotor_control.laws.params import ParamSpec
from hexrotor_control.laws.trajectory import MinimumJerk, ScenarioReference, attitude_setpoint
from hexrotor_sim.plant.rotation import quat_to_euler
from hexrotor_sim.plant.vehicle import nominal_airframe
from hexrotor_sim.scenarios.schema import ScenarioError, load

PARAMS: tuple[ParamSpec, ...] = (
    *RATE_PARAMS,
    ParamSpec("scenario", "helix", description="shipped scenario name or path to a scenario YAML"),
    ParamSpec("lockstep", True, description="lockstep graph (KEEP_ALL QoS, stamps checked against its own ticks) or wall clock"),
    ParamSpec("goal_max_speed", 1.0, 0.05, 20.0, "m/s", "peak speed of a minimum-jerk move to a command/pose goal"),
)


class TrajectoryNode(GraphNode):
    """Reference generator node (see module docstring)."""

    def __init__(self, **kwargs) -> None:  # noqa: ANN003
        super().__init__("trajectory_node", **kwargs)
        p = declare(self, PARAMS)
        try:
            self.scenario = load(p["scenario"])
        except ScenarioError as exc:
            raise StartupError(f"parameter 'scenario': {exc}") from None
        self.goal_max_speed = p["goal_max_speed"]
        self.attitude_only = self.scenario.is_attitude_only
        self.reference = None if self.attitude_only else ScenarioReference(self.scenario.compile())
        self.goal: MinimumJerk | None = None
        self.airframe = nominal_airframe()
        self.period_ns = round(NS_PER_S / p["position_rate"])
        self.tick = TickCache(self.period_ns)
        self.lockstep = p["lockstep"]
        self.last_ns = 0
        q = qos(p["lockstep"])
        if self.attitude_only:
            self.att_pub = self.counted_publisher(QuaternionStamped, "command/attitude", q)
            self.thrust_pub = self.counted_publisher(Vector3Stamped, "command/thrust", q)
        else:
            self.traj_pub = self.counted_publisher(MultiDOFJointTrajectory, "command/trajectory", q)
            # the whole reference once, latched, for Foxglove's 3D panel and the analysis
            self.path_pub = self.counted_publisher(Path, "reference_path", LATCHED_QOS)
            self.path_pub.publish(self._path())
        self.declare_inputs(q)
        self.guarded_subscription(PoseStamped, "command/pose", self._on_goal, q, ())  # a user's goals: admitted by extra_publishers
        # both time modes: the odometry ticks of the position grid (on the wall clock too, so
        # that tick 0 has a reference and the graph starts closed-loop)
        self.guarded_subscription(Odometry, "odometry", self._on_odometry_data, q, ("sim_node",), raw=True)  # only its stamp is read
        what = "attitude setpoints" if self.attitude_only else "reference"
        sim = "sim time (/clock)" if self.get_parameter("use_sim_time").value else "system time"
        mode = "lockstep" if self.lockstep else "wall clock"
        sc = self.scenario
        self.announce(f"scenario '{sc.name}' ({sc.duration:g} s): {what} at {p['position_rate']:g} Hz on the odometry ticks, {mode}, {sim}")

    def waiting_for(self) -> str:
        """Its ticks come with the odometry."""
        return "waiting for odometry"

    def _path(self) -> Path:
        """The scenario's reference sampled at 10 Hz, as nav_msgs/Path in ``world``."""
        path = Path()
        path.header.frame_id = "world"
        n = int(self.scenario.duration * 10) + 1
        for i in range(n):
            t = i / 10.0
            ps = PoseStamped()
            ps.header.stamp = to_msg_time(round(t * NS_PER_S))
            ps.header.frame_id = "world"
            ref = self.reference(t)
            ps.pose.position.x, ps.pose.position.y, ps.pose.position.z = (float(c) for c in ref.position)
            ps.pose.orientation.w = 1.0
            path.poses.append(ps)
        return path

    def reference_at(self, t: float):  # noqa: ANN201
        """PositionReference at scenario time ``t`` (goal move if one is active)."""
        if self.goal is not None:
            return self.goal(t)
        return self.reference(t)

    def _publish(self, ns: int) -> None:
        t = ns / NS_PER_S
        self.last_ns = ns
        if self.attitude_only:
            af = self.airframe
            q, th = setpoint_bytes(ns, attitude_setpoint(self.scenario, t, af.mass, af.gravity))
            out = [(self.att_pub, q), (self.thrust_pub, th)]
        else:
            out = [(self.traj_pub, trajectory_msg(ns, self.reference_at(t)))]
        self.tick.answer(ns, self.with_diagnostics(out, ns, "goal" if self.goal is not None else "scenario"))

    def _on_odometry_data(self, data: bytes) -> None:
        ns = self.decoded("odometry", stamp_ns, data)
        if ns is not None:
            self._on_tick(ns)

    def _on_odometry(self, msg: Odometry) -> None:
        self._on_tick(from_msg_time(msg.header.stamp))

    def _on_tick(self, ns: int) -> None:
        if not self.observers_matched():
            return  # lockstep start: the sim re-sends this tick until it is answered
        if not self.stamp_ok("odometry", ns) or not self.tick.due(ns):
            return
        self._publish(ns)

    def _on_goal(self, msg: PoseStamped) -> None:
        if self.attitude_only:
            self.get_logger().warning("attitude-only scenario: command/pose ignored")
            return
        self.count_in("command/pose")  # no stamp check: a goal typed by hand is often stamped 0
        if not self.accept("command/pose", pose_problem(msg, self.limits, WORLD_FRAME)):
            return
        p, o = msg.pose.position, msg.pose.orientation
        goal = np.array([p.x, p.y, p.z])
        yaw = quat_to_euler(o.x, o.y, o.z, o.w)[2] if (o.x, o.y, o.z, o.w) != (0.0, 0.0, 0.0, 0.0) else 0.0
        t = self.last_ns / NS_PER_S
        self.goal = MinimumJerk(self.reference_at(t), goal, yaw, t, self.goal_max_speed)
        self.get_logger().info(f"goal {goal.round(3).tolist()} yaw {yaw:.3f}: minimum-jerk move of {self.goal.duration:.2f} s")


def main(argv: list[str] | None = None) -> int:
    """Console entry point ``trajectory_node``."""
    return run_node(TrajectoryNode, argv)


if __name__ == "__main__":
    sys.exit(main())
