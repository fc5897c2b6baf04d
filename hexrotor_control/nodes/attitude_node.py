"""attitude_node: command filter + attitude law + mixer.

Subscribes ``odometry``, ``command/attitude`` and ``command/thrust``; publishes
``command/motor_speed`` (sensor_msgs/JointState, ``velocity`` = six rotor speeds in rad/s)
stamped with the tick it answers, and ``debug/attitude/{sliding_surface,k1,k2,torque}`` plus
``debug/attitude/{euler,setpoint}`` (roll, pitch, yaw of the measurement and the setpoint, rad)
for plotting.

Lockstep: answers every odometry tick; on ticks of the position grid it first waits for
the setpoint stamped with the same tick. Wall clock: a ROS timer at ``attitude_rate``,
which starts computing once the first setpoint is in (as in lockstep, the law and its
command filter start from the first real setpoint; the sim holds hover until then).
"""

from __future__ import annotations

import sys

import numpy as np
from geometry_msgs.msg import QuaternionStamped, Vector3Stamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from hexrotor_control.loops import ATTITUDE_NODE_PARAMS, AttitudeLoop, LoopConfig, attitude_groups
from hexrotor_control.params import ParameterError, ParamSpec
from hexrotor_sim.scenario import ScenarioError, load
from hexrotor_sim.vehicle import known_efficiency, nominal_airframe

from .common import (
    BODY_FRAME,
    NS_PER_S,
    WORLD_FRAME,
    GraphNode,
    StartupError,
    declare,
    declare_groups,
    from_msg_time,
    motor_msg,
    odometry_arrays,
    qos,
    run_node,
    setpoint_from_msgs,
    vector_msg,
)
from .lockstep import TickCache

PARAMS: tuple[ParamSpec, ...] = (
    *ATTITUDE_NODE_PARAMS,
    ParamSpec("lockstep", True, description="answer odometry ticks instead of a timer"),
    ParamSpec("scenario", "", description="scenario whose fault list the mixer is told of (oracle detection; empty = none)"),
)


class AttitudeNode(GraphNode):
    """Attitude controller node (see module docstring)."""

    def __init__(self, **kwargs) -> None:  # noqa: ANN003
        super().__init__("attitude_node", **kwargs)
        own = declare(self, PARAMS)
        groups = declare_groups(self, attitude_groups())
        lockstep = own.pop("lockstep")
        scenario = own.pop("scenario")
        try:
            self.scenario = load(scenario) if scenario else None
        except ScenarioError as exc:
            raise StartupError(f"parameter 'scenario': {exc}") from None
        self.efficiency: list[float] | None = None
        q = qos(lockstep)
        try:
            cfg = LoopConfig.from_trees(None, {**own, **groups})
        except (ParameterError, ValueError) as exc:
            raise StartupError(str(exc)) from None
        self.loop = AttitudeLoop(cfg, nominal_airframe())
        self.tick = TickCache(round(NS_PER_S / cfg.attitude_rate))
        self.setpoint_period_ns = round(NS_PER_S / cfg.attitude["position_rate"])
        self.lockstep = lockstep
        self.odom: tuple[int, Odometry] | None = None
        self.att: tuple[int, QuaternionStamped] | None = None
        self.thrust: tuple[int, Vector3Stamped] | None = None
        self.setpoint_ns: int | None = None
        self.motor_pub = self.counted_publisher(JointState, "command/motor_speed", q)
        self.debug_pubs = {
            k: self.counted_publisher(Vector3Stamped, f"debug/attitude/{k}", q) for k in ("sliding_surface", "k1", "k2", "torque", "euler", "setpoint")
        }
        self.create_subscription(Odometry, "odometry", self._on_odometry, q)
        self.create_subscription(QuaternionStamped, "command/attitude", self._on_attitude, q)
        self.create_subscription(Vector3Stamped, "command/thrust", self._on_thrust, q)
        if not lockstep:
            self.create_timer(1.0 / cfg.attitude_rate, self._on_timer)

    def _on_odometry(self, msg: Odometry) -> None:
        if not self.observers_matched():
            return  # lockstep start: the sim re-sends this tick until it is answered
        ns = from_msg_time(msg.header.stamp)
        self.odom = (ns, msg)
        if self.lockstep and self.tick.due(ns):
            self._try()

    def _on_attitude(self, msg: QuaternionStamped) -> None:
        self.att = (from_msg_time(msg.header.stamp), msg)
        self._take_setpoint()

    def _on_thrust(self, msg: Vector3Stamped) -> None:
        self.thrust = (from_msg_time(msg.header.stamp), msg)
        self._take_setpoint()

    def _take_setpoint(self) -> None:
        """Adopt a setpoint once both halves with the same stamp are in."""
        if self.att is None or self.thrust is None or self.att[0] != self.thrust[0]:
            return
        if self.setpoint_ns is not None and self.att[0] <= self.setpoint_ns:
            return
        sp = setpoint_from_msgs(self.att[1], self.thrust[1])
        if not all(np.isfinite([sp.roll, sp.pitch, sp.yaw, sp.thrust])):
            self.get_logger().error("ignoring non-finite setpoint")
            return
        self.loop.set_setpoint(sp)
        self.setpoint_ns = self.att[0]
        if self.lockstep:
            self._try()

    def _try(self) -> None:
        if self.odom is None:
            return
        ns = self.odom[0]
        if not self.tick.due(ns):
            return
        if ns % self.setpoint_period_ns == 0 and self.setpoint_ns != ns:
            return  # a position tick: wait for its setpoint
        self._compute(ns)

    def _on_timer(self) -> None:
        # as in lockstep: no law update before the first setpoint (the sim holds hover)
        if self.odom is not None and self.setpoint_ns is not None:
            self._compute(self.get_clock().now().nanoseconds)

    def _compute(self, ns: int) -> None:
        _, _, eta, w = odometry_arrays(self.odom[1])
        if self.scenario is not None:
            eff = known_efficiency(self.scenario, ns / NS_PER_S)
            if eff is not None and eff != self.efficiency:
                self.loop.mixer.set_efficiency(eff)
                self.efficiency = eff
                self.get_logger().warning(f"rotor efficiencies now {eff}: re-allocating")
        cmd = self.loop.step(eta, w)
        dbg = self.loop.law.debug()
        sp = self.loop.setpoint
        out = [
            (self.debug_pubs["torque"], vector_msg(ns, BODY_FRAME, self.loop.torque)),
            (self.debug_pubs["euler"], vector_msg(ns, WORLD_FRAME, eta)),
            (self.debug_pubs["setpoint"], vector_msg(ns, WORLD_FRAME, (sp.roll, sp.pitch, sp.yaw))),
        ]
        for k in ("sliding_surface", "k1", "k2"):
            if k in dbg:
                out.append((self.debug_pubs[k], vector_msg(ns, BODY_FRAME, dbg[k])))
        out.append((self.motor_pub, motor_msg(ns, cmd)))
        self.tick.answer(ns, out)


def main(argv: list[str] | None = None) -> int:
    """Console entry point ``attitude_node``."""
    return run_node(AttitudeNode, argv)


if __name__ == "__main__":
    sys.exit(main())
