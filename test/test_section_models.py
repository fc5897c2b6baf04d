"""The paper's section models: the kernels, and the graph, the runner and the batched runner flying them alike."""

import copy
import math

import numpy as np
import pytest
import yaml

from hexrotor_control.laws.attitude_calculation import force_from_attitude
from hexrotor_control.laws.loops import AttitudeLoop, LoopConfig, PositionLoop
from hexrotor_control.laws.params import load_ros_params, preset_paths
from hexrotor_control.laws.types import PositionReference
from hexrotor_control.runner.batch import simulate_batch
from hexrotor_control.runner.run import simulate
from hexrotor_sim.plant.section_models import PointMassPlant, RotationalPlant
from hexrotor_sim.plant.vehicle import nominal_airframe
from hexrotor_sim.scenarios.schema import ScenarioError, from_dict, load, scenario_dir

SECTION = {"position_point_mass": ("position", "point_mass_ideal_attitude"), "attitude_rotational_only": ("attitude", "rotational_only")}
#: the model changes of docs/results.md's "what the paper's numbers need" that are scenario files: base, the one key that differs
VARIANTS = {
    "position_rotors_unbounded": ("position", "vehicle", {"rotor_speed_max": 5000.0}),
    "attitude_rotors_unbounded": ("attitude", "vehicle", {"rotor_speed_max": 5000.0}),
}


def _yaml(name: str) -> dict:
    return yaml.safe_load((scenario_dir() / f"{name}.yaml").read_text())


def config(preset: str, pc: str | None, ac: str, position_overrides: dict | None = None) -> LoopConfig:
    """A preset with the laws chosen and position-node overrides (nested groups), as the graph gets them."""
    paths = preset_paths(preset)
    pt, at = load_ros_params(paths, "position_node"), load_ros_params(paths, "attitude_node")
    if pc:
        pt["controller"] = pc
    at["controller"] = ac
    for group, values in (position_overrides or {}).items():
        pt.setdefault(group, {}).update(values)
    return LoopConfig.from_trees(pt, at)


def short(name: str, duration: float, tmp_path=None):  # noqa: ANN001, ANN201
    d = _yaml(name)
    d["duration"] = duration
    if tmp_path is None:
        return from_dict(d)
    p = tmp_path / f"{name}.yaml"
    p.write_text(yaml.safe_dump(d))
    return p


@pytest.mark.parametrize("name", sorted(SECTION))
def test_section_scenarios_are_the_paper_scenarios_on_another_plant(name):
    base, model = SECTION[name]
    d, b = _yaml(name), _yaml(base)
    assert d.pop("plant") == {"model": model}
    for k in ("name", "description"):
        d.pop(k), b.pop(k)
    assert d == b
    assert load(name).plant.model == model and load(base).plant.model == "rigid_body"


@pytest.mark.parametrize("name", sorted(VARIANTS))
def test_model_change_scenarios_differ_from_the_paper_scenarios_in_one_key(name):
    base, key, value = VARIANTS[name]
    d, b = _yaml(name), _yaml(base)
    assert d.pop(key) == value and key not in b
    for k in ("name", "description"):
        d.pop(k), b.pop(k)
    assert d == b


def test_rotor_speed_max_parameter_lifts_the_controllers_rotor_limit():
    """Both loops build on the airframe with the nodes' rotor_speed_max; 0 (every preset) keeps the nominal airframe."""
    af = nominal_airframe()
    cfg = config("paper", "ta_smrc", "ga_stsmc")
    assert cfg.position["rotor_speed_max"] == 0.0 and AttitudeLoop(cfg, af).airframe is af
    big = LoopConfig.from_trees({"rotor_speed_max": 5000.0}, {"rotor_speed_max": 5000.0})
    att, pos = AttitudeLoop(big, af), PositionLoop(big, af)
    assert att.airframe.rotor_speed_max == 5000.0 and att.mixer.w2_max == 5000.0**2
    hover = af.mass * af.gravity
    w = att.mixer.mix(8.0 * hover, np.zeros(3))  # beyond the nominal rotors' thrust: not clipped
    np.testing.assert_allclose(af.thrust_coefficient * np.sum(w**2), 8.0 * hover, rtol=1e-9)
    assert not att.mixer.saturated and np.all(w > af.rotor_speed_max)
    sp = pos.step(np.zeros(3), np.zeros(3), PositionReference(position=np.array([0.0, 0.0, 50.0])))
    assert sp.thrust > af.max_thrust  # the thrust limit scales with the rotors' top speed


def test_a_section_model_refuses_the_scenarios_it_cannot_fly():
    pos, att = _yaml("position"), _yaml("attitude")
    for d, model in ((att, "point_mass_ideal_attitude"), (pos, "rotational_only")):
        d = copy.deepcopy(d)
        d["plant"] = {"model": model}
        with pytest.raises(ScenarioError, match="plant.model"):
            from_dict(d)
    d = copy.deepcopy(pos)
    d["plant"] = {"model": "point_mass_ideal_attitude"}
    d["faults"] = [{"rotor": 1, "time": 1.0}]
    with pytest.raises(ScenarioError, match="no rotors"):
        from_dict(d)


def test_point_mass_integrates_the_held_thrust_exactly():
    af = nominal_airframe()
    plant = PointMassPlant(af)
    roll = 0.3
    q = (math.sin(roll / 2), 0.0, 0.0, math.cos(roll / 2))
    thrust = 1.5 * af.mass * af.gravity
    plant.set_attitude_command(q, thrust)
    plant.set_command(np.zeros(6))  # the rotors act on nothing
    plant.advance(500)
    t = 0.5
    a = thrust / af.mass * np.array([0.0, -math.sin(roll), math.cos(roll)]) - [0.0, 0.0, af.gravity]
    np.testing.assert_allclose(plant.position, 0.5 * a * t * t, rtol=0, atol=1e-12)  # RK4 is exact on a constant acceleration
    np.testing.assert_allclose(plant.velocity, a * t, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(plant.quaternion, q)
    np.testing.assert_array_equal(plant.angular_velocity, 0.0)


def test_rotational_model_is_eq6_with_r_equal_identity_and_holds_the_position():
    af = nominal_airframe()
    plant = RotationalPlant(af, disturbance=lambda t: ((5.0, 5.0, 5.0), (0.0, 2.0, 0.0), (0.0, 0.0, 0.0)))
    plant.reset(position=(1.0, 2.0, 3.0), velocity=(1.0, 0.0, 0.0))
    plant.set_command(np.full(6, af.hover_speed))  # zero torque
    plant.advance(400)
    t = 0.4
    np.testing.assert_allclose(plant.eta, [0.0, 0.5 * 2.0 * t * t, 0.0], rtol=0, atol=1e-12)  # eta'' = d_w, no R(eta) in eta'
    np.testing.assert_allclose(plant.angular_velocity, [0.0, 2.0 * t, 0.0], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(plant.position, [1.0, 2.0, 3.0])
    np.testing.assert_array_equal(plant.velocity, 0.0)
    from hexrotor_sim.plant.rotation import quat_to_euler

    np.testing.assert_allclose(quat_to_euler(*plant.quaternion), plant.eta, rtol=0, atol=1e-12)


def test_ideal_attitude_delivers_the_position_laws_force_with_the_limits_off():
    cfg = config("paper", "ta_smrc", "ga_stsmc", {"limits": {"enabled": False}})
    r = simulate(short("position_point_mass", 1.0), cfg)
    assert r.ok
    s, m = r.series, nominal_airframe().mass
    # the setpoint of tick k is the attitude of the odometry of tick k+1: R(q) e3 T / m is the law's u
    for k in range(0, 240, 5):
        roll, pitch, yaw = s["euler"][k + 1]
        np.testing.assert_allclose(force_from_attitude(roll, pitch, yaw, s["thrust"][k], m), s["force"][k], rtol=1e-9, atol=1e-9)


def _compare(a, b, atol=1e-9):  # noqa: ANN001
    assert a.status == b.status
    for key in ("position", "velocity", "quaternion", "angular_velocity", "rotor_cmd", "torque", "force"):
        np.testing.assert_allclose(a.series[key], b.series[key], rtol=0, atol=atol, err_msg=key)


@pytest.mark.parametrize("name,pc", [("position_point_mass", "ta_smrc"), ("attitude_rotational_only", None)])
def test_batch_equals_single_runner_on_a_section_model(name, pc):
    cfg = config("paper", pc, "ga_stsmc")
    sc = short(name, 1.0)
    other = from_dict({**_yaml(name), "duration": 1.0, "name": "other", "initial_state": {"position": [0.1, 0.0, 0.0], "attitude": [0.05, 0.0, 0.0]}})
    single = [simulate(x, cfg) for x in (sc, other)]
    for a, b in zip(single, simulate_batch([sc, other], cfg)):
        _compare(a, b)
    assert not np.allclose(single[0].series["quaternion"], single[1].series["quaternion"])


@pytest.mark.slow
@pytest.mark.parametrize(
    "name,pc,limits", [("position_point_mass", "ta_smrc", True), ("position_point_mass", "ta_smrc", False), ("attitude_rotational_only", None, True)]
)
def test_graph_equals_runner_on_a_section_model(ros_context, tmp_path, name, pc, limits):
    pytest.importorskip("rclpy")
    from hexrotor_control.tools.bringup.composed import InProcessGraph
    from hexrotor_control.tools.bringup.monitoring import score
    from hexrotor_control.tools.bringup.spec import GraphSpec

    path = short(name, 1.0, tmp_path)
    spec = GraphSpec(str(path), pc, "ga_stsmc", "paper", parameters={} if limits else {"position_node": {"limits.enabled": False}})
    graph = InProcessGraph([spec], ros_context, "events")
    try:
        assert graph.spin_until_done(timeout=300)
        res = score(graph.monitors[0], spec)
    finally:
        graph.close()
    runner = simulate(load(path), config("paper", pc, "ga_stsmc", None if limits else {"limits": {"enabled": False}}))
    assert len(res.series["t"]) == 250
    # the point mass takes the setpoint, not the rotors: their commands act on nothing there, and differ from the
    # runner's where the attitude node's input checks act (without the limits it refuses setpoints steeper than 60 deg)
    for key in ("position", "velocity", "quaternion", "angular_velocity") + (("rotor_cmd", "torque") if pc is None else ()):
        np.testing.assert_allclose(res.series[key], runner.series[key], rtol=0, atol=1e-9, err_msg=key)
    moved = runner.series["position"][-1] - runner.series["position"][0]
    assert (np.linalg.norm(moved) > 0.1) == (pc is not None)  # the point mass flies; the rotational model holds the position


def test_the_paper_scenarios_are_section_4_1():
    """§4.1: P(0) = 0, eta(0) = 0, p_d, d_v, d_w and eta_d = pi/6 as read; k1(0) = 2, k2(0) = 5 in the paper preset."""
    t = np.array([0.0, 0.7, 3.0, 9.5])
    pos = load("position").compile()
    np.testing.assert_allclose(
        pos.position.sample(t), np.stack([2 * np.exp(-0.1 * t) + np.cos(t), 5 * np.exp(-0.1 * t) + np.sin(t), np.exp(-0.1 * t) - 0.5 * np.sin(2 * t)], 1)
    )
    for name in ("position", "attitude", "position_point_mass", "attitude_rotational_only"):
        sc = load(name)
        c = sc.compile()
        assert sc.initial_state.position == [0.0, 0.0, 0.0] and sc.initial_state.attitude == [0.0, 0.0, 0.0] and sc.duration == 10.0
        np.testing.assert_allclose(c.angular_acceleration.sample(t), np.stack([np.log1p(t), np.log1p(t), np.log1p(2 * t)], 1))
        if sc.is_attitude_only:
            np.testing.assert_allclose(c.attitude.sample(t), np.full((4, 3), np.pi / 6))
        else:
            np.testing.assert_allclose(c.acceleration.sample(t), np.stack([1.5 * np.sin(t), np.sin(t), 2 * np.cos(t)], 1))
    ga = LoopConfig.from_file("paper").attitude_groups["ga_stsmc"]
    assert (ga["k1_init"], ga["k2_init"]) == (2.0, 5.0)
