"""The batched runner against the single-vehicle runner, sample by sample (must-show 1 of the campaign issue)."""

import copy

import numpy as np
import pytest
import yaml

from hexrotor_control.loops import LoopConfig
from hexrotor_sim.batch import simulate_batch
from hexrotor_sim.run import simulate
from hexrotor_sim.scenario import from_dict, scenario_dir

BASE = yaml.safe_load((scenario_dir() / "helix.yaml").read_text())


def _sample(name: str, **changes) -> dict:
    d = copy.deepcopy(BASE)
    d["name"] = name
    for path, value in changes.items():
        node = d
        *keys, leaf = path.split("__")
        for k in keys:
            node = node.setdefault(k, {})
        node[leaf] = value
    return d


SAMPLES = [
    _sample("nominal"),
    _sample("heavy_lagging", vehicle={"mass_scale": 1.15, "inertia_scale": [1.2, 0.8, 1.1], "motor_time_constant": 0.02, "thrust_coefficient_scale": 0.95}),
    _sample(
        "windy_noisy",
        wind={"velocity": ["1.5 + sin(t)", -1.0, 0.0], "drag_coefficient": 0.3},
        odometry_noise={"position": 0.003, "velocity": 0.01, "attitude": 0.002, "angular_velocity": 0.01, "seed": 4},
    ),
    _sample("rotor_fault_realloc", faults=[{"rotor": 2, "time": 4.0, "efficiency": 0.0}], allocation={"reallocate": True, "detection_delay": 0.1}),
    _sample(
        "rotor_fault_blind", faults=[{"rotor": 1, "time": 5.0, "efficiency": 0.0}], initial_state={"position": [0.05, -0.02, 0.0], "attitude": [0.02, 0, 0.1]}
    ),
    _sample(
        "long_arm_weak_yaw", vehicle={"arm_length_scale": 1.1, "moment_coefficient_scale": 0.8}, disturbance={"acceleration": ["0.8*sin(0.7*t)", 0.3, 0.1]}
    ),
]


def _compare(single, batched) -> None:
    assert batched.status.split(":")[0] == single.status.split(":")[0], (single.scenario, single.status, batched.status)
    assert batched.status.split(" s:")[0] == single.status.split(" s:")[0]  # same tick
    assert len(batched.series["t"]) == len(single.series["t"])
    for key in ("position", "velocity", "quaternion", "angular_velocity", "rotor_cmd", "torque", "force"):
        np.testing.assert_allclose(batched.series[key], single.series[key], rtol=0, atol=1e-9, err_msg=f"{single.scenario}: {key}")
    assert set(batched.metrics) == set(single.metrics)
    for k, v in single.metrics.items():
        assert batched.metrics[k] == pytest.approx(v, rel=1e-9, abs=1e-9, nan_ok=True), (single.scenario, k)


@pytest.mark.parametrize("pair", [("ta_smrc", "ga_stsmc"), ("smc", "smc"), ("pid", "pid")])
def test_batch_equals_single_runner_sample_by_sample(pair):
    scenarios = [from_dict(d) for d in SAMPLES]
    cfg = LoopConfig.from_file("bounded", *pair)
    batched = simulate_batch(scenarios, cfg)
    statuses = []
    for sc, b in zip(scenarios, batched):
        single = simulate(sc, cfg)
        _compare(single, b)
        statuses.append(single.ok)
    if pair[0] == "ta_smrc":
        assert statuses == [True, True, True, True, False, True]  # the blind rotor failure flips, as in docs/results.md


def test_batch_of_one_and_attitude_scenario():
    sc = from_dict(yaml.safe_load((scenario_dir() / "attitude.yaml").read_text()))
    cfg = LoopConfig.from_file("bounded")
    _compare(simulate(sc, cfg), simulate_batch([sc], cfg)[0])
