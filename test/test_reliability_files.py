"""Reliability, continued: a node killed in the multi-process bringup, bad parameter and scenario files, the
scenario loader fuzzed, and the ROS-free pieces (Link, frozen integrators, setpoint checks)."""

import math
import os
import re
import signal
import time

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

pytest.importorskip("rclpy")


from hexrotor_control.graph.checks import Link  # noqa: E402
from hexrotor_control.graph.messages import setpoint_msgs  # noqa: E402
from hexrotor_control.laws.types import AttitudeSetpoint  # noqa: E402
from hexrotor_sim.scenarios.schema import ScenarioError, from_dict, load  # noqa: E402
from test.test_reliability import HELIX, TICK, _scenario_file, wild  # noqa: E402

from .processes import alive as _alive  # noqa: E402


# ------------------------------------------------------------ node crash (multi-process)
@pytest.mark.slow
def test_sigkill_position_node_failsafe_report_and_closed_bag(start_bringup, tmp_path):
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    p = start_bringup(["--scenario", "helix", "--record", str(tmp_path), "--failsafe-grace", "5", "--multi-process"])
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
    assert re.search(r"failsafe: attitude_node entered setpoint_lost", err), err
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
    assert ("attitude_node", "setpoint_lost") in modes


# ------------------------------------------------------------ files
def test_parameter_file_errors_name_the_file_and_exit_2(run_node, tmp_path):
    broken = tmp_path / "broken.yaml"
    broken.write_text("/**:\n  ros__parameters:\n    position_rate: [1,\n")
    bad = tmp_path / "range.yaml"
    bad.write_text("/**/position_node:\n  ros__parameters:\n    failsafe:\n      reference_timeout: -1.0\n")
    for path, name in ((broken, None), (bad, "failsafe.reference_timeout")):
        r = run_node("position_node", ["--ros-args", "--params-file", str(path)])
        assert r.returncode == 2 and str(path) in r.stderr, r.stderr
        assert name is None or name in r.stderr


def test_bad_scenario_file_names_field_and_file_exit_2(tmp_path, run_bringup):
    path = _scenario_file(tmp_path, "bad_fault", 5.0, [{"topic": "odometry", "drop": 1.5}])
    r = run_bringup(["--scenario", path])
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
    from hexrotor_control.laws.loops import ATTITUDE_CONTROLLERS, POSITION_CONTROLLERS
    from hexrotor_control.laws.types import PositionReference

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
    from hexrotor_control.graph.checks import attitude_setpoint_problem, input_limits, thrust_problem

    lim = input_limits()
    q, th = setpoint_msgs(0, AttitudeSetpoint(0.1, -0.2, 1.0, 20.0))
    assert attitude_setpoint_problem(q, lim, "world", math.radians(60)) is None and thrust_problem(th, "base_link", 100.0) is None
    q, _ = setpoint_msgs(0, AttitudeSetpoint(1.3, 0.0, 0.0, 20.0))
    assert "tilt" in attitude_setpoint_problem(q, lim, "world", math.radians(60))
    th.vector.z = 1e9
    assert "outside" in thrust_problem(th, "base_link", 100.0)
