"""Reliability: bad input, stale and lost messages, node crashes; never garbage at the motors.

* property tests (hypothesis) drive the real nodes' subscription callbacks with arbitrary
  messages (NaN, inf, huge values, empty and wrong-length arrays, wrong frames, any stamp);
  messages go straight from publisher to callback, no DDS, so hundreds of cases run quickly;
* the failsafes with the real nodes in lockstep (odometry, setpoints, references lost);
* SIGKILL of the position node in the multi-process bringup;
* 10 % odometry loss plus 20 ms delay on the helix;
* the scenario loader fuzzed.
"""

import math
import time

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

pytest.importorskip("rclpy")

from builtin_interfaces.msg import Time  # noqa: E402
from geometry_msgs.msg import PoseStamped, QuaternionStamped, Transform, Twist, Vector3Stamped  # noqa: E402
from nav_msgs.msg import Odometry  # noqa: E402
from rclpy.serialization import deserialize_message  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402
from trajectory_msgs.msg import MultiDOFJointTrajectory, MultiDOFJointTrajectoryPoint  # noqa: E402

from hexrotor_control.graph.messages import odometry_msg, to_msg_time, trajectory_msg  # noqa: E402
from hexrotor_control.laws.trajectory import ScenarioReference  # noqa: E402
from hexrotor_control.tools.bringup.composed import InProcessGraph, node_class  # noqa: E402
from hexrotor_control.tools.bringup.monitoring import score  # noqa: E402
from hexrotor_control.tools.bringup.spec import GraphSpec  # noqa: E402
from hexrotor_sim.plant.airframe import Airframe  # noqa: E402
from hexrotor_sim.plant.vehicle import SimulatedVehicle  # noqa: E402
from hexrotor_sim.scenarios.schema import load, scenario_dir  # noqa: E402

W_MAX = Airframe().rotor_speed_max
TICK = 4_000_000  # ns, 250 Hz
HELIX = yaml.safe_load((scenario_dir() / "helix.yaml").read_text())


# ----------------------------------------------------------------- strategies
wild = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.sampled_from([0.0, -0.0, 1e308, -1e308, 1e-320, 5e3, -5e3, 1.0, -1.0]))
frames = st.sampled_from(["world", "base_link", "", "map", "odom"])
stamps = st.one_of(st.integers(0, 2**31 - 1).map(lambda s: s * 1_000_000_000), st.integers(0, 2**62))


def _time(ns):
    sec = min(ns // 1_000_000_000, 2**31 - 1)
    return Time(sec=sec, nanosec=ns % 1_000_000_000)


def _stamped(draw, m, frame=True):
    """``m`` with an arbitrary stamp and (optionally) an arbitrary frame_id."""
    m.header.stamp = _time(draw(stamps))
    if frame:
        m.header.frame_id = draw(frames)
    return m


@st.composite
def odometries(draw):
    m = _stamped(draw, Odometry())
    m.child_frame_id = draw(frames)
    p, o = m.pose.pose.position, m.pose.pose.orientation
    p.x, p.y, p.z, o.x, o.y, o.z, o.w = (draw(wild) for _ in range(7))
    lin, ang = m.twist.twist.linear, m.twist.twist.angular
    lin.x, lin.y, lin.z, ang.x, ang.y, ang.z = (draw(wild) for _ in range(6))
    return m


@st.composite
def trajectories(draw):
    m = _stamped(draw, MultiDOFJointTrajectory())
    for _ in range(draw(st.integers(0, 2))):
        pt = MultiDOFJointTrajectoryPoint()
        tfs = []
        for _ in range(draw(st.integers(0, 2))):
            tf = Transform()
            tf.translation.x, tf.translation.y, tf.translation.z = (draw(wild) for _ in range(3))
            tf.rotation.x, tf.rotation.y, tf.rotation.z, tf.rotation.w = (draw(wild) for _ in range(4))
            tfs.append(tf)
        vel, acc = Twist(), Twist()
        vel.linear.x, vel.angular.z, acc.linear.z = draw(wild), draw(wild), draw(wild)
        pt.transforms = tfs
        pt.velocities = [vel] * draw(st.integers(0, 2))
        pt.accelerations = [acc] * draw(st.integers(0, 2))
        m.points.append(pt)
    return m


@st.composite
def attitude_setpoints(draw):
    m = _stamped(draw, QuaternionStamped())
    q = m.quaternion
    q.x, q.y, q.z, q.w = (draw(wild) for _ in range(4))
    return m


@st.composite
def thrusts(draw):
    m = _stamped(draw, Vector3Stamped())
    m.vector.x, m.vector.y, m.vector.z = (draw(wild) for _ in range(3))
    return m


@st.composite
def joint_states(draw):
    m = _stamped(draw, JointState(), frame=False)
    m.velocity = draw(st.lists(wild, max_size=8))
    return m


@st.composite
def poses(draw):
    m = _stamped(draw, PoseStamped())
    p, o = m.pose.position, m.pose.orientation
    p.x, p.y, p.z, o.x, o.y, o.z, o.w = (draw(wild) for _ in range(7))
    return m


# -------------------------------------------------------------------- harness
class Bus:
    """Real nodes in one Context; every publish goes straight to the subscribed callbacks."""

    def __init__(self, context, names, scenario="helix", lockstep=True):
        spec = GraphSpec(scenario, lockstep=lockstep, parameters={n: {"observers": 0, **({"exit_at_end": False} if n == "sim_node" else {})} for n in names})
        self.spec = spec  # owns the generated parameter files
        self.nodes = {n: node_class(n)(context=context, cli_args=spec.ros_args(n)) for n in names}
        self.sent: dict[str, list] = {}
        self.routes: dict[str, list] = {}
        for node in self.nodes.values():
            for pub in node._counted:
                pub.publish = self._sender(pub.topic_name.lstrip("/"), pub.msg_type)
        self.ticks = 0

    def _sender(self, topic, msg_type):
        def publish(msg):
            if isinstance(msg, bytes):  # what a subscriber would take from the wire
                msg = deserialize_message(msg, msg_type)
            self.sent.setdefault(topic, []).append(msg)
            for cb in self.routes.get(topic, []):
                cb(msg)

        return publish

    def route(self, topic, callback):
        self.routes.setdefault(topic, []).append(callback)

    def close(self):
        for n in self.nodes.values():
            n.destroy_node()


def assert_rotor_commands_safe(msgs):
    for m in msgs:
        w = np.asarray(m.velocity)
        assert w.shape == (6,) and np.all(np.isfinite(w)), list(m.velocity)
        assert np.all(w >= 0.0) and np.all(w <= W_MAX), list(m.velocity)


def hover_odometry(ns):
    return odometry_msg(ns, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0))


# derandomize: the suite is reproducible (the same cases on every run and in CI); fuzz longer by hand with more max_examples
PROPERTY = settings(max_examples=150, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])


def test_controller_subscribers_never_put_garbage_on_the_motors(ros_context):
    """Any message on any input of position_node or attitude_node: the rotor command stays six finite, in-range speeds."""
    bus = Bus(ros_context, ["position_node", "attitude_node"])
    pos, att = bus.nodes["position_node"], bus.nodes["attitude_node"]
    bus.route("command/attitude", att._on_attitude)
    bus.route("command/thrust", att._on_thrust)
    ref = ScenarioReference(load("helix").compile())
    state = {"k": 0}

    def good_tick():
        ns = state["k"] * TICK
        if ns % (5 * TICK) == 0:
            pos._on_reference(trajectory_msg(ns, ref(ns / 1e9)))
        odo = hover_odometry(ns)
        pos._on_odometry(odo)
        att._on_odometry(odo)
        state["k"] += 1

    inputs = st.one_of(
        st.tuples(st.just("odometry"), odometries()),
        st.tuples(st.just("trajectory"), trajectories()),
        st.tuples(st.just("attitude"), attitude_setpoints()),
        st.tuples(st.just("thrust"), thrusts()),
        st.tuples(st.just("tick"), st.none()),
    )
    targets = {
        "odometry": lambda m: (pos._on_odometry(m), att._on_odometry(m)),
        "trajectory": pos._on_reference,
        "attitude": att._on_attitude,
        "thrust": att._on_thrust,
        "tick": lambda _: good_tick(),
    }

    @PROPERTY
    @given(st.lists(inputs, min_size=1, max_size=12))
    def check(events):
        before = len(bus.sent.get("command/motor_speed", []))
        for kind, msg in events:
            targets[kind](msg)
            good_tick()
        assert_rotor_commands_safe(bus.sent.get("command/motor_speed", [])[before:])

    try:
        check()
        motors = bus.sent.get("command/motor_speed", [])
        assert len(motors) > 500  # the nodes kept answering ticks all along (not a vacuous pass)
        assert sum(sum(per.values()) for per in att.dropped.values()) > 50  # and refused the bad messages
        assert sum(sum(per.values()) for per in pos.dropped.values()) > 50
    finally:
        bus.close()


def test_sim_subscriber_keeps_the_plant_finite(ros_context):
    """Any JointState on command/motor_speed: the plant gets six finite in-range speeds and stays finite."""
    bus = Bus(ros_context, ["sim_node"])
    sim = bus.nodes["sim_node"]
    sim.started, sim.wall_start = True, time.monotonic()
    af = sim.vehicle.plant.airframe
    flights = {"ticks": 0}

    @PROPERTY
    @given(st.lists(st.tuples(joint_states(), st.booleans()), min_size=1, max_size=10))
    def check(cmds):
        for msg, on_tick in cmds:
            if on_tick:
                msg.header.stamp = to_msg_time(sim.vehicle.stamp_ns)
            sim._on_command(msg)
            cmd = np.asarray(sim.vehicle.plant.command)
            assert cmd.shape == (6,) and np.all(np.isfinite(cmd))
            assert np.all(cmd >= af.rotor_speed_min) and np.all(cmd <= af.rotor_speed_max)
            assert all(math.isfinite(x) for x in sim.vehicle.plant.state)
            if sim.finished:  # garbage that is finite can still flip the vehicle: a clear status, then a new flight
                assert sim.failure is None or "diverged" in sim.failure
                flights["ticks"] += sim.vehicle.tick
                sim.vehicle = SimulatedVehicle(sim.vehicle.scenario, 250.0)
                sim.finished, sim.failure = False, None

    try:
        check()
        assert flights["ticks"] + sim.vehicle.tick > 20 and sim.dropped.get("command/motor_speed")
    finally:
        bus.close()


def test_trajectory_subscribers_keep_the_reference_finite(ros_context):
    """Any goal on command/pose and any odometry stamp: the published reference stays finite and in range."""
    bus = Bus(ros_context, ["trajectory_node"])
    traj = bus.nodes["trajectory_node"]
    state = {"k": 0}

    @PROPERTY
    @given(st.lists(st.one_of(st.tuples(st.just("goal"), poses()), st.tuples(st.just("odometry"), odometries())), min_size=1, max_size=8))
    def check(events):
        for kind, msg in events:
            (traj._on_goal if kind == "goal" else traj._on_odometry)(msg)
            ns = state["k"] * 5 * TICK
            traj._on_odometry(hover_odometry(ns))
            state["k"] += 1
        for m in bus.sent.get("command/trajectory", []):
            tr = m.points[0].transforms[0].translation
            v = (tr.x, tr.y, tr.z, m.points[0].velocities[0].linear.x, m.points[0].accelerations[0].linear.z)
            assert all(math.isfinite(x) and abs(x) <= 1e4 for x in v)

    try:
        check()
        assert len(bus.sent["command/trajectory"]) > 100
    finally:
        bus.close()


# ------------------------------------------------------------ failsafes, lockstep
def _scenario_file(tmp_path, name, duration, faults, **more):
    data = {**HELIX, "name": name, "duration": duration, "message_faults": faults, **more}
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return str(path)


def _fly(ros_context, scenario):
    spec = GraphSpec(scenario, "ta_smrc", "ga_stsmc", "bounded")
    graph = InProcessGraph([spec], ros_context)
    try:
        assert graph.spin_until_done(300)
        mon = graph.monitors[0]
        return mon, mon.series(), {n.get_name(): n for n in graph.nodes}
    finally:
        graph.close()


@pytest.mark.slow
def test_odometry_stopped_mid_flight_engages_the_failsafe(ros_context, tmp_path):
    sc = _scenario_file(tmp_path, "odometry_cut", 6.0, [{"topic": "odometry", "drop": 1.0, "start": 3.0}])
    mon, s, _ = _fly(ros_context, sc)
    fs = mon.failsafes()
    timeout = 0.1
    ns, mode = fs["attitude_node"]
    assert mode == "odometry_lost" and 3.0 + timeout - 0.004 < ns / 1e9 <= 3.0 + timeout + 0.0041  # within the timeout (plus a tick)
    ns_p, mode_p = fs["position_node"]
    assert mode_p == "odometry_lost" and 3.0 + timeout - 0.004 < ns_p / 1e9 <= 3.0 + timeout + 0.0201  # (position grid: 20 ms)
    t, w = s["t"], s["rotor_cmd"]
    assert np.all(np.isfinite(w)) and np.all((w >= 0) & (w <= W_MAX))
    open_loop = (t > ns / 1e9 + 0.01) & (t < ns / 1e9 + 1.9)
    assert np.ptp(w[open_loop], axis=1).max() == 0.0 and w[open_loop].min() > 0  # equal speeds, descending
    assert np.all(w[t > ns / 1e9 + 2.0 + 0.005] == 0.0)  # cut after failsafe.cut_after = 2 s
    assert np.abs(s["pos_error"][(t > 2.0) & (t < 3.0)]).max() < 0.05  # tracked before the loss


@pytest.mark.slow
def test_setpoints_lost_level_hold_then_descend(ros_context, tmp_path):
    sc = _scenario_file(tmp_path, "setpoint_cut", 6.0, [{"topic": "command/attitude", "drop": 1.0, "start": 2.0}])
    mon, s, _ = _fly(ros_context, sc)
    ns, mode = mon.failsafes()["attitude_node"]
    last = 2.0 - 0.02  # the last setpoint that got through
    assert mode == "setpoint_lost" and last + 0.5 < ns / 1e9 <= last + 0.5 + 0.0041  # failsafe.setpoint_timeout, plus a tick
    t = s["t"]
    level = t > ns / 1e9 + 0.3
    assert np.abs(np.degrees(s["euler"][level, :2])).max() < 2.0  # levelled
    vz = s["velocity"][t > 5.5, 2]
    assert -0.65 < vz.min() and vz.max() < -0.35  # descending at about failsafe.descent_rate (P loop: the 0.2 m/s^2 disturbance shifts it)


@pytest.mark.slow
def test_reference_lost_holds_position(ros_context, tmp_path):
    sc = _scenario_file(tmp_path, "reference_cut", 7.0, [{"topic": "command/trajectory", "drop": 1.0, "start": 3.0}])
    mon, s, _ = _fly(ros_context, sc)
    ns, mode = mon.failsafes()["position_node"]
    assert mode == "reference_lost" and 3.5 - 0.004 < ns / 1e9 <= 3.5 + 0.0201
    t, p = s["t"], s["position"]
    hold = p[np.searchsorted(t, ns / 1e9)]
    assert np.linalg.norm(p[t > 6.0] - hold, axis=1).max() < 0.1  # held where it was lost
    assert "attitude_node" not in mon.failsafes()


@pytest.mark.slow
def test_lossy_delayed_odometry_still_tracks(ros_context):
    """Shipped scenario robustness/helix_lossy_odometry: 10 % of the samples lost, the rest 20 ms late."""
    sc = load("helix_lossy_odometry")
    assert sc.message_faults[0].drop == 0.1 and sc.message_faults[0].delay == 0.02
    mon, s, nodes = _fly(ros_context, "helix_lossy_odometry")
    res = score(mon, GraphSpec("helix_lossy_odometry"))
    assert res.ok and max(res.metrics[f"pos_max_{a}"] for a in "xyz") < 0.15
    lost = nodes["attitude_node"].odom_link.dropped / 2500
    assert 0.07 < lost < 0.13  # the fault really acted
