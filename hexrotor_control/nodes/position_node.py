"""position_node: position law + attitude calculation.

Subscribes ``odometry`` and ``command/trajectory``; publishes ``command/attitude``
(geometry_msgs/QuaternionStamped) and ``command/thrust`` (geometry_msgs/Vector3Stamped,
z = collective thrust in N), stamped with the tick they answer, and the law's internals on
``debug/position/{sliding_surface,disturbance_estimate,force}`` (Vector3Stamped).

Lockstep: computes when the odometry and the reference stamped with the same position
tick are both in. Wall clock: a ROS timer at ``position_rate`` with the latest of each; the
reference is shifted to the odometry sample's stamp with its own velocity and acceleration
(second order), so a reference up to a period older does not show up as a tracking error.
"""

from __future__ import annotations

import sys

from geometry_msgs.msg import QuaternionStamped, Vector3Stamped
from nav_msgs.msg import Odometry
from trajectory_msgs.msg import MultiDOFJointTrajectory

from hexrotor_control.loops import POSITION_NODE_PARAMS, LoopConfig, PositionLoop, position_groups
from hexrotor_control.params import ParameterError, ParamSpec
from hexrotor_sim.vehicle import nominal_airframe

from .common import (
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
from .lockstep import TickCache

PARAMS: tuple[ParamSpec, ...] = (*POSITION_NODE_PARAMS, ParamSpec("lockstep", True, description="answer odometry ticks instead of a timer"))


class PositionNode(GraphNode):
    """Position controller node (see module docstring)."""

    def __init__(self, **kwargs) -> None:  # noqa: ANN003
        super().__init__("position_node", **kwargs)
        own = declare(self, PARAMS)
        groups = declare_groups(self, position_groups())
        lockstep = own.pop("lockstep")
        q = qos(lockstep)
        try:
            cfg = LoopConfig.from_trees({**own, **groups}, None)
        except (ParameterError, ValueError) as exc:
            raise StartupError(str(exc)) from None
        self.loop = PositionLoop(cfg, nominal_airframe())
        self.tick = TickCache(round(NS_PER_S / cfg.position_rate))
        self.odom: tuple[int, Odometry] | None = None
        self.ref: tuple[int, MultiDOFJointTrajectory] | None = None
        self.att_pub = self.counted_publisher(QuaternionStamped, "command/attitude", q)
        self.thrust_pub = self.counted_publisher(Vector3Stamped, "command/thrust", q)
        self.debug_pubs = {k: self.counted_publisher(Vector3Stamped, f"debug/position/{k}", q) for k in ("sliding_surface", "disturbance_estimate", "force")}
        self.lockstep = lockstep
        self.create_subscription(Odometry, "odometry", self._on_odometry, q)
        self.create_subscription(MultiDOFJointTrajectory, "command/trajectory", self._on_reference, q)
        if not lockstep:
            self.create_timer(1.0 / cfg.position_rate, self._on_timer)

    def _on_odometry(self, msg: Odometry) -> None:
        if not self.observers_matched():
            return  # lockstep start: the sim re-sends this tick until it is answered
        ns = from_msg_time(msg.header.stamp)
        self.odom = (ns, msg)
        if self.lockstep and self.tick.due(ns):
            self._try()

    def _on_reference(self, msg: MultiDOFJointTrajectory) -> None:
        if not msg.points or not msg.points[0].transforms:
            self.get_logger().error("ignoring empty trajectory message")
            return
        self.ref = (from_msg_time(msg.header.stamp), msg)
        if self.lockstep:
            self._try()

    def _try(self) -> None:
        if self.odom is None or self.ref is None or self.odom[0] != self.ref[0]:
            return
        ns = self.odom[0]
        if not self.tick.due(ns):
            return
        self._compute(ns)

    def _on_timer(self) -> None:
        if self.odom is not None and self.ref is not None:
            self._compute(self.get_clock().now().nanoseconds)

    def _compute(self, ns: int) -> None:
        p, v, _, _ = odometry_arrays(self.odom[1])
        ref = trajectory_reference(self.ref[1])
        dt = (self.odom[0] - self.ref[0]) / NS_PER_S
        if dt != 0.0:  # wall clock only: align the reference with the odometry sample's time
            ref.position = ref.position + ref.velocity * dt + 0.5 * ref.acceleration * dt * dt
            ref.velocity = ref.velocity + ref.acceleration * dt
            ref.yaw += ref.yaw_rate * dt
        sp = self.loop.step(p, v, ref)
        q, th = setpoint_msgs(ns, sp)
        dbg = self.loop.law.debug()
        out = [(self.debug_pubs["force"], vector_msg(ns, WORLD_FRAME, self.loop.force))]
        # internals a law does not have (PID has no sliding surface) are not published as zeros
        out += [(self.debug_pubs[k], vector_msg(ns, WORLD_FRAME, dbg[k])) for k in ("sliding_surface", "disturbance_estimate") if k in dbg]
        out += [(self.att_pub, q), (self.thrust_pub, th)]
        self.tick.answer(ns, out)


def main(argv: list[str] | None = None) -> int:
    """Console entry point ``position_node``."""
    return run_node(PositionNode, argv)


if __name__ == "__main__":
    sys.exit(main())
