"""Issue 7: bad input, stale and lost messages, node crashes; never garbage at the motors.

* property tests (hypothesis) drive the real nodes' subscription callbacks with arbitrary
  messages (NaN, inf, huge values, empty and wrong-length arrays, wrong frames, any stamp);
  messages go straight from publisher to callback, no DDS, so hundreds of cases run quickly;
* the failsafes with the real nodes in lockstep (odometry, setpoints, references lost);
* SIGKILL of the position node in the multi-process bringup;
* 10 % odometry loss plus 20 ms delay on the helix;
* the scenario loader fuzzed.
"""

import math
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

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
from rclpy.time import Time as RclTime  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402
from trajectory_msgs.msg import MultiDOFJointTrajectory, MultiDOFJointTrajectoryPoint  # noqa: E402

from hexrotor_control.bringup import GraphSpec, InProcessGraph, node_class, score  # noqa: E402
from hexrotor_control.nodes.common import odometry_msg, setpoint_msgs, to_msg_time, trajectory_msg  # noqa: E402
from hexrotor_control.safety import Link  # noqa: E402
from hexrotor_control.trajectory import ScenarioReference  # noqa: E402
from hexrotor_control.types import AttitudeSetpoint  # noqa: E402
from hexrotor_sim.airframe import Airframe  # noqa: E402
from hexrotor_sim.scenario import ScenarioError, from_dict, load, scenario_dir  # noqa: E402
from hexrotor_sim.vehicle import SimulatedVehicle  # noqa: E402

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


def test_odometry_stopped_mid_flight_engages_the_failsafe(ros_context, tmp_path):
    sc = _scenario_file(tmp_path, "odometry_cut", 6.0, [{"topic": "odometry", "drop": 1.0, "start": 3.0}])
    mon, s, _ = _fly(ros_context, sc)
    fs = mon.failsafes()
    timeout = 0.1
    ns, mode = fs["/attitude_node"]
    assert mode == "odometry_lost" and 3.0 + timeout - 0.004 < ns / 1e9 <= 3.0 + timeout + 0.0041  # within the timeout (plus a tick)
    ns_p, mode_p = fs["/position_node"]
    assert mode_p == "odometry_lost" and 3.0 + timeout - 0.004 < ns_p / 1e9 <= 3.0 + timeout + 0.0201  # (position grid: 20 ms)
    t, w = s["t"], s["rotor_cmd"]
    assert np.all(np.isfinite(w)) and np.all((w >= 0) & (w <= W_MAX))
    open_loop = (t > ns / 1e9 + 0.01) & (t < ns / 1e9 + 1.9)
    assert np.ptp(w[open_loop], axis=1).max() == 0.0 and w[open_loop].min() > 0  # equal speeds, descending
    assert np.all(w[t > ns / 1e9 + 2.0 + 0.005] == 0.0)  # cut after failsafe.cut_after = 2 s
    assert np.abs(s["pos_error"][(t > 2.0) & (t < 3.0)]).max() < 0.05  # tracked before the loss


def test_setpoints_lost_level_hold_then_descend(ros_context, tmp_path):
    sc = _scenario_file(tmp_path, "setpoint_cut", 6.0, [{"topic": "command/attitude", "drop": 1.0, "start": 2.0}])
    mon, s, _ = _fly(ros_context, sc)
    ns, mode = mon.failsafes()["/attitude_node"]
    last = 2.0 - 0.02  # the last setpoint that got through
    assert mode == "setpoint_lost" and last + 0.5 < ns / 1e9 <= last + 0.5 + 0.0041  # failsafe.setpoint_timeout, plus a tick
    t = s["t"]
    level = t > ns / 1e9 + 0.3
    assert np.abs(np.degrees(s["euler"][level, :2])).max() < 2.0  # levelled
    vz = s["velocity"][t > 5.5, 2]
    assert -0.65 < vz.min() and vz.max() < -0.35  # descending at about failsafe.descent_rate (P loop: the 0.2 m/s^2 disturbance shifts it)


def test_reference_lost_holds_position(ros_context, tmp_path):
    sc = _scenario_file(tmp_path, "reference_cut", 7.0, [{"topic": "command/trajectory", "drop": 1.0, "start": 3.0}])
    mon, s, _ = _fly(ros_context, sc)
    ns, mode = mon.failsafes()["/position_node"]
    assert mode == "reference_lost" and 3.5 - 0.004 < ns / 1e9 <= 3.5 + 0.0201
    t, p = s["t"], s["position"]
    hold = p[np.searchsorted(t, ns / 1e9)]
    assert np.linalg.norm(p[t > 6.0] - hold, axis=1).max() < 0.1  # held where it was lost
    assert "/attitude_node" not in mon.failsafes()


def test_lossy_delayed_odometry_still_tracks(ros_context):
    """Shipped scenario robustness/helix_lossy_odometry: 10 % of the samples lost, the rest 20 ms late."""
    sc = load("helix_lossy_odometry")
    assert sc.message_faults[0].drop == 0.1 and sc.message_faults[0].delay == 0.02
    mon, s, nodes = _fly(ros_context, "helix_lossy_odometry")
    res = score(mon, "helix_lossy_odometry", GraphSpec("helix_lossy_odometry"))
    assert res.ok and max(res.metrics[f"pos_max_{a}"] for a in "xyz") < 0.15
    lost = nodes["attitude_node"].odom_link.dropped / 2500
    assert 0.07 < lost < 0.13  # the fault really acted


# ------------------------------------------------------------ node crash (multi-process)
def _alive(pid):
    try:
        return Path(f"/proc/{pid}/stat").read_text().split()[2] != "Z"
    except FileNotFoundError:
        return False


def test_sigkill_position_node_failsafe_report_and_closed_bag(domain_id, tmp_path):
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    cmd = [
        sys.executable,
        "-m",
        "hexrotor_control.bringup",
        "--domain-id",
        str(domain_id),
        "--scenario",
        "helix",
        "--record",
        str(tmp_path),
        "--failsafe-grace",
        "5",
    ]
    p = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    pids, lines, end = {}, [], time.monotonic() + 90
    while time.monotonic() < end:
        line = p.stderr.readline()
        lines.append(line)
        m = re.search(r"started (\w+) \(pid (\d+)", line)
        if m:
            pids[m.group(1)] = int(m.group(2))
        if "tick 0 published" in line:
            break
    assert set(pids) == {"sim_node", "trajectory_node", "position_node", "attitude_node", "recorder_node"}, "".join(lines)
    time.sleep(2.0)  # mid-flight
    assert p.poll() is None
    os.kill(pids["position_node"], signal.SIGKILL)
    out, err = p.communicate(timeout=120)
    err = "".join(lines) + err
    assert p.returncode != 0
    assert f"position_node (pid {pids['position_node']}) was killed by SIGKILL" in err, err
    assert re.search(r"failsafe: /attitude_node entered setpoint_lost", err), err
    deadline = time.monotonic() + 15
    while any(_alive(pid) for pid in pids.values()) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(_alive(pid) for pid in pids.values())
    bag = next(tmp_path.iterdir())
    assert (bag / "metadata.yaml").exists()  # the recorder closed the bag
    modes = []
    with open(next(bag.glob("*.mcap")), "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        assert reader.get_summary() is not None
        for _, _, _, msg in reader.iter_decoded_messages(topics=["/diagnostics"]):
            modes += [(s.name, s.message) for s in msg.status]
    assert ("/attitude_node", "setpoint_lost") in modes


# ------------------------------------------------------------ files
def test_parameter_file_errors_name_the_file_and_exit_2(domain_id, tmp_path):
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    broken = tmp_path / "broken.yaml"
    broken.write_text("/**:\n  ros__parameters:\n    position_rate: [1,\n")
    bad = tmp_path / "range.yaml"
    bad.write_text("/**/position_node:\n  ros__parameters:\n    failsafe:\n      reference_timeout: -1.0\n")
    for path, name in ((broken, None), (bad, "failsafe.reference_timeout")):
        r = subprocess.run(
            [sys.executable, "-m", "hexrotor_control.nodes.position_node", "--ros-args", "--params-file", str(path)],
            env=env,
            capture_output=True,
            text=True,
            timeout=60,
        )
        assert r.returncode == 2 and str(path) in r.stderr, r.stderr
        assert name is None or name in r.stderr


def test_bad_scenario_file_names_field_and_file_exit_2(tmp_path):
    path = _scenario_file(tmp_path, "bad_fault", 5.0, [{"topic": "odometry", "drop": 1.5}])
    r = subprocess.run([sys.executable, "-m", "hexrotor_control.bringup", "--scenario", path], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and path in r.stderr and "message_faults.0.drop" in r.stderr, r.stderr


# ------------------------------------------------------------ fuzzed loader
_valid_keys = list(HELIX) + ["faults", "message_faults", "wind", "vehicle", "odometry_noise", "initial_state", "allocation"]
_expr_text = st.text(alphabet="t0123456789.+-*/()^ eE,sincoxpqrtlgabhmMHvd_[]'\"!", max_size=40)
_leaf = st.one_of(
    st.none(), st.booleans(), st.integers(), wild, _expr_text, st.sampled_from(["t", "sin(t)", "9**9**9", "1e400", "nan", ".inf", "exp(exp(99))"])
)
_values = st.recursive(
    _leaf,
    lambda ch: st.one_of(st.lists(ch, max_size=4), st.dictionaries(st.one_of(st.sampled_from(_valid_keys), st.text(max_size=6)), ch, max_size=4)),
    max_leaves=12,
)


@st.composite
def mutated_scenarios(draw):
    data = yaml.safe_load(yaml.safe_dump(HELIX))
    for _ in range(draw(st.integers(1, 4))):
        key = draw(st.sampled_from(_valid_keys))
        if key in data and isinstance(data[key], dict) and data[key] and draw(st.booleans()):
            sub = draw(st.sampled_from(sorted(data[key])))
            data[key][sub] = draw(_values)
        elif (
            key == "reference"
            and isinstance(data.get("reference"), dict)
            and isinstance(data["reference"].get("position"), list)
            and data["reference"]["position"]
            and draw(st.booleans())
        ):
            position = data["reference"]["position"]
            position[draw(st.integers(0, len(position) - 1))] = draw(st.one_of(_expr_text, wild))
        else:
            data[key] = draw(_values)
    return data


@settings(max_examples=300, deadline=None, derandomize=True)
@given(st.one_of(mutated_scenarios(), _values))
def test_fuzzed_scenario_data_raises_only_scenario_error(data):
    try:
        from_dict(data, "fuzz.yaml")
    except ScenarioError as exc:
        assert str(exc).strip()


@settings(max_examples=150, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.one_of(st.text(max_size=200), st.binary(max_size=200), mutated_scenarios().map(yaml.safe_dump)))
def test_fuzzed_scenario_files_raise_only_scenario_error(tmp_path, content):
    path = tmp_path / "fuzz.yaml"
    (path.write_bytes if isinstance(content, bytes) else path.write_text)(content)
    try:
        load(path)
    except ScenarioError as exc:
        assert str(exc).strip()


def test_expressions_cannot_run_python():
    for text in ("__import__('os').system('true')", "().__class__.__bases__", "t.__class__", "lambda: 0", "[t]", "t if t else t", "open('x')"):
        data = {**HELIX, "reference": {**HELIX["reference"], "position": [text, 0, 0]}}
        with pytest.raises(ScenarioError, match="reference.position"):
            from_dict(data)


# ------------------------------------------------------------ core pieces
def test_link_drops_deterministically_and_delays_exactly():
    class F:
        topic, drop, delay, start, end, seed = "odometry", 0.1, 0.02, 1.0, 9.0, 3

    a, b = Link("odometry", [F()]), Link("odometry", [F()])
    seen = []
    for k in range(2500):
        ns = k * TICK
        a.offer(ns, k)
        b.offer(ns, k)
        a.offer(ns, k)  # a re-send changes nothing
        got = a.latest(ns)
        seen.append(None if got is None else got[1])
        assert b.latest(ns) == got
    assert 0.08 < a.dropped / 2000 < 0.12  # 2000 ticks inside [1, 9) s
    assert seen[:250] == list(range(250))  # before start: undelayed, nothing lost
    inside = [k - s for k, s in enumerate(seen) if 300 <= k < 2200 and s is not None]
    assert min(inside) == 5  # 20 ms = 5 ticks late
    assert Link("command/trajectory", [F()]).faults == []


def test_every_integrator_holds_while_frozen():
    from hexrotor_control.loops import ATTITUDE_CONTROLLERS, POSITION_CONTROLLERS
    from hexrotor_control.types import PositionReference

    ref = PositionReference(np.array([1.0, -1.0, 2.0]))
    for name, cls in POSITION_CONTROLLERS.items():
        law = cls({}, gravity=9.81)
        law.freeze_adaptation(True)
        before = {k: np.copy(v) for k, v in vars(law).items() if isinstance(v, np.ndarray)}
        for _ in range(50):
            law.update(0.02, np.zeros(3), np.zeros(3), ref)
        for k in ("integral", "disturbance_estimate"):
            if k in before:
                assert np.array_equal(getattr(law, k), before[k]), (name, k)
    inertia = np.array([0.03, 0.03, 0.05])
    for name, cls in ATTITUDE_CONTROLLERS.items():
        law = cls({}, inertia=inertia)
        law.freeze_adaptation(True)
        before = {k: np.copy(v) for k, v in vars(law).items() if isinstance(v, np.ndarray)}
        for _ in range(50):
            law.update(0.004, np.array([0.3, -0.2, 0.1]), np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3))
        for k in ("integral", "k1", "k2"):
            if k in before:
                assert np.array_equal(getattr(law, k), before[k]), (name, k)


def test_attitude_setpoint_and_thrust_checks():
    from hexrotor_control.safety import attitude_setpoint_problem, input_limits, thrust_problem

    lim = input_limits()
    q, th = setpoint_msgs(0, AttitudeSetpoint(0.1, -0.2, 1.0, 20.0))
    assert attitude_setpoint_problem(q, lim, "world", math.radians(60)) is None and thrust_problem(th, "base_link", 100.0) is None
    q, _ = setpoint_msgs(0, AttitudeSetpoint(1.3, 0.0, 0.0, 20.0))
    assert "tilt" in attitude_setpoint_problem(q, lim, "world", math.radians(60))
    th.vector.z = 1e9
    assert "outside" in thrust_problem(th, "base_link", 100.0)


# ------------------------------------------------------------ wall clock
def test_wall_clock_starts_with_the_controllers_and_tracks(ros_context, tmp_path):
    """Wall clock: time starts once the controllers listen, and every tick gets a control update."""
    sc = _scenario_file(tmp_path, "helix_short", 4.0, [])
    spec = GraphSpec(sc, "ta_smrc", "ga_stsmc", "bounded", lockstep=False)
    graph = InProcessGraph([spec], ros_context)
    try:
        assert graph.spin_until_done(60)
        mon = graph.monitors[0]
        res = score(mon, sc, spec)
        assert mon.ticks() >= 0.95 * 1000 and not mon.failsafes()
        assert res.ok and max(res.metrics[f"pos_max_{a}"] for a in "xyz") < 0.15 and res.metrics["att_max_deg"] < 10.0, res.metrics
    finally:
        graph.close()


def test_wall_clock_watchdog_engages_the_odometry_failsafe_when_samples_stop(ros_context):
    bus = Bus(ros_context, ["attitude_node"], lockstep=False)
    att = bus.nodes["attitude_node"]
    clock = att.get_clock()
    q, th = setpoint_msgs(0, AttitudeSetpoint(0.0, 0.0, 0.0, 12.7))
    att._on_attitude(q)
    att._on_thrust(th)
    try:
        for k in range(10):  # odometry drives the loop
            att._on_odometry(hover_odometry(k * TICK))
        assert len(bus.sent["command/motor_speed"]) == 10
        for k in range(10, 60):  # the clock goes on, no odometry: the watchdog computes
            clock.set_ros_time_override(RclTime(nanoseconds=k * TICK))
            att._watchdog()
        assert att.failsafe.mode == "odometry_lost"
        last = np.asarray(bus.sent["command/motor_speed"][-1].velocity)
        assert np.ptp(last) == 0.0 and last[0] == att.failsafe.open_loop_speed
        # one watchdog update, at the first clock tick with the odometry older than failsafe.odometry_timeout (0.1 s)
        assert len(bus.sent["command/motor_speed"]) == 11 and att.failsafe.since_ns == 35 * TICK  # 140 ms - 36 ms > 0.1 s
    finally:
        bus.close()


def test_tick_cache_replays_only_a_re_sent_tick():
    """A second input after a tick is answered (a reference before the next odometry) must not publish the answer again."""
    from hexrotor_control.nodes.lockstep import TickCache

    sent: list[str] = []

    class Pub:
        def publish(self, msg: str) -> None:
            sent.append(msg)

    cache = TickCache(period_ns=20)
    assert cache.pending(0) and not cache.pending(5)  # off the grid
    cache.answer(0, [(Pub(), "answer 0")])
    assert sent == ["answer 0"]
    assert not cache.pending(0) and cache.pending(20)
    assert sent == ["answer 0"]  # pending never replays
    assert not cache.due(0)  # the sim re-sent tick 0: replayed
    assert sent == ["answer 0", "answer 0"]
    assert cache.due(20) and sent == ["answer 0", "answer 0"]


def test_wall_clock_timer_firing_counts_for_its_own_tick_until_three_quarters_late():
    from hexrotor_control.nodes.sim_node import due_tick

    p = 0.004
    assert [due_tick(10 * p + d, p) for d in (-0.0011, -0.0001, 0.0, 0.0026, 0.0029)] == [9, 10, 10, 10, 10]
    assert due_tick(10 * p + 0.0031, p) == 11  # a whole tick behind: caught up


def test_wall_clock_late_command_is_waited_for_within_the_grace_then_held(ros_context):
    """A command that misses its timer firing: the tick waits for it (its odometry goes out late); past the grace the plant holds the last one."""
    bus = Bus(ros_context, ["sim_node"], lockstep=False)
    sim = bus.nodes["sim_node"]
    period = sim.vehicle.period
    hover = sim.vehicle.plant.command.tolist()

    def command(k):
        msg = JointState(velocity=hover)
        msg.header.stamp = to_msg_time(k * TICK)
        sim._on_command(msg)

    def timer_fires(k):  # the tick timer, k periods after the start
        sim.wall_start = time.monotonic() - k * period
        sim._wall_tick()

    def out():
        return [RclTime.from_msg(m.header.stamp).nanoseconds // TICK for m in bus.sent["odometry"]]

    try:
        sim._start()
        command(0)  # tick 0 answered: time runs, tick 1 is integrated ahead of its timer
        timer_fires(1)
        assert out()[-1] == 1 and sim.vehicle.stamp_ns == TICK
        timer_fires(2)  # tick 1's command is not in yet: tick 2 waits for it
        assert out()[-1] == 1 and sim._waiting is not None
        timer_fires(2)  # a second firing while waiting changes nothing
        assert out()[-1] == 1
        command(1)  # within the grace: integrated with its own command, tick 2 goes out now
        assert out()[-1] == 2 and sim._waiting is None
        assert sim.waits.n == 1 and sim.late_commands == 0
        timer_fires(3)
        assert out()[-1] == 2 and sim._waiting is not None
        sim._grace_over()  # the grace is over: tick 2 is integrated with the command held, tick 3 goes out
        assert out()[-1] == 3 and sim.late_commands == 1 and sim.waits.n == 1
        assert sim.vehicle.stamp_ns == 3 * TICK  # nothing integrated ahead of tick 3's command
        command(2)  # the late one, after all: too late to be this tick's
        assert sim.vehicle.stamp_ns == 3 * TICK and out()[-1] == 3
        command(3)
        timer_fires(4)
        assert out()[-1] == 4 and sim.late_commands == 1
        sim._grace = 0.0  # no grace: a late command is held at once
        timer_fires(5)
        assert out()[-1] == 5 and sim.late_commands == 2 and sim._waiting is None
        t = sim.timing()
        assert t["waited_ticks"] == 1 and t["late_commands"] == 2
        assert t["timer_late"]["n"] == 5 and t["timer_late"]["max_us"] < 0.5 * period * 1e6  # every firing but the one while waiting
    finally:
        bus.close()
