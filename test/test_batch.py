"""The batched runner against the single-vehicle runner, sample by sample."""

import copy

import numpy as np
import pytest
import yaml

from hexrotor_control.laws.loops import LoopConfig
from hexrotor_control.runner.batch import simulate_batch
from hexrotor_control.runner.run import simulate
from hexrotor_sim.scenarios.schema import ScenarioError, from_dict, scenario_dir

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


def test_batch_equals_single_runner_with_the_yaw_rate_feedforward():
    """``command_filter.rate_feedforward`` (its rate estimate is per sample) on a reference with a yaw step, nominal and noisy."""
    base = yaml.safe_load((scenario_dir() / "validate" / "hover_steps.yaml").read_text())
    noisy = {**copy.deepcopy(base), "name": "noisy", "odometry_noise": {"attitude": 0.003, "angular_velocity": 0.01, "seed": 3}}
    scenarios = [from_dict({**base, "name": "nominal"}), from_dict(noisy)]
    cfg = LoopConfig.from_file("bounded", "pid", "pid")
    cfg.attitude_groups["command_filter"]["rate_feedforward"] = (0.0, 0.0, 1.0)
    for sc, b in zip(scenarios, simulate_batch(scenarios, cfg)):
        single = simulate(sc, cfg)
        _compare(single, b)
        assert single.metrics["att_lag_max_yaw_deg"] < 1.0  # the plain filter lags the 0.8 rad step by about 4 deg


def test_batch_of_one_and_attitude_scenario():
    sc = from_dict(yaml.safe_load((scenario_dir() / "attitude.yaml").read_text()))
    cfg = LoopConfig.from_file("bounded")
    _compare(simulate(sc, cfg), simulate_batch([sc], cfg)[0])


def test_expressions_of_one_shape_share_one_compiled_function_and_evaluate_together():
    """Templates: numbers are arguments (exact doubles), equal shapes share code, and a group evaluates as its members alone."""
    from hexrotor_sim.scenarios.expressions import sample_many, vector

    texts = ["A*sin(w*t) + 0.2", "A*cos(w*t + pi/4)", "A*sin(w*t)"]
    fns = [vector(texts, {"A": a, "w": w}, "d") for a, w in ((0.5, 1.3), (1.7, 0.61), (0.123456789012345678, 2.0))]
    assert len({id(f._vector) for f in fns}) == 1  # one compiled function for the three samples
    t = np.linspace(0.0, 10.0, 2001)
    together = np.empty((3, 3, t.size))
    sample_many(fns, t, together)
    for g, f in enumerate(fns):
        np.testing.assert_array_equal(together[g], f.sample(t).T)  # the same bits as alone
        assert f(0.7) == pytest.approx(list(f.sample(np.array([0.7]))[0]), rel=1e-15, abs=1e-15)  # scalar and vector agree
    # the constant goes in as the double it is (sympy's printer would round it to 15 digits)
    assert vector(["k*t"], {"k": 0.12345678901234568}, "k")(1.0) == [0.12345678901234568]
    other = vector(["A*exp(-w*t)", "0", "0"], {"A": 1.0, "w": 2.0}, "d")
    assert other._vector is not fns[0]._vector
    with pytest.raises(ValueError, match="one template"):
        sample_many([fns[0], other], t, np.empty((2, 3, t.size)))


def test_unfolded_constants_are_arguments_parsed_once_and_checked_with_their_values():
    """``fold=False`` (the disturbances): one parse for every value of the constants, the text's own order of operations, the values checked."""
    from hexrotor_sim.scenarios.expressions import ExpressionError, sample_many, vector

    texts = ["kw*(0.2 + 0.2*sin(fw*t))", "kw*0.1*sin(fw*t)", "0.3"]
    fns = [vector(texts, {"kw": kw, "fw": fw, "unused": 9.0}, "d", fold=False) for kw, fw in ((1.3, 0.7), (0.123456789012345678, 1.45), (0.0, 0.5))]
    assert len({id(f.exprs) for f in fns}) == 1 and len({id(f._vector) for f in fns}) == 1  # parsed and compiled once
    t = np.linspace(0.0, 10.0, 1001)
    together = np.empty((3, 3, t.size))
    sample_many(fns, t, together)
    for g, (kw, fw) in enumerate(((1.3, 0.7), (0.123456789012345678, 1.45), (0.0, 0.5))):
        np.testing.assert_array_equal(together[g, 0], kw * (0.2 + 0.2 * np.sin(fw * t)))  # not sympy's distributed 0.2*kw + 0.2*kw*sin
        np.testing.assert_array_equal(together[g, 2], 0.3)
        np.testing.assert_array_equal(together[g], fns[g].sample(t).T)
        assert fns[g](2.5) == pytest.approx(list(fns[g].sample(np.array([2.5]))[0]), rel=1e-15, abs=1e-15)
    # texts without constants are the folded ones (shipped scenarios keep their bits)
    assert vector(["0.5*sin(0.5*t)"], {"kw": 1.0}, "d", fold=False) is vector(["0.5*sin(0.5*t)"], {}, "d")
    with pytest.raises(ExpressionError, match=r"d\[0\].*not a finite"):
        vector(["log(k)*t"], {"k": 0.0}, "d", fold=False)  # the constant part with its value
    with pytest.raises(ExpressionError, match="unknown name"):
        vector(["k*foo"], {"k": 1.0}, "d", fold=False)
    bad = yaml.safe_load((scenario_dir() / "helix.yaml").read_text())
    bad["constants"]["k"] = 1.0
    bad["disturbance"]["acceleration"] = ["sqrt(k - t)", 0, 0]  # not finite after 1 s: refused when loaded
    with pytest.raises(ScenarioError, match=r"disturbance.acceleration\[0\]: not finite"):
        from_dict(bad)


def test_metrics_of_a_batch_equal_each_run_scored_alone():
    """score_batch over a (B, n, ...) batch gives each sample's score exactly (the campaign scores batches)."""
    from hexrotor_sim import metrics as mt

    rng = np.random.default_rng(3)
    n, b = 600, 4
    t = np.arange(n) * 0.004
    series = {
        "t": t,
        "att_error": rng.normal(0, 0.02, (b, n, 3)),
        "setpoint": rng.normal(0, 0.3, (b, n, 3)),
        "pos_error": rng.normal(0, 0.05, (b, n, 3)) + np.linspace(1.0, 0.0, n)[None, :, None],
        "force": rng.normal(9.8, 1.0, (b, n, 3)),
        "torque": rng.normal(0, 0.1, (b, n, 3)),
        "rotor_cmd": rng.normal(400, 5, (b, n, 6)),
        "rotor_saturated": (rng.random((b, n)) < 0.1).astype(float),
        "k1": np.cumsum(np.abs(rng.normal(0, 1e-3, (b, n, 3))) * (rng.random((b, n, 3)) < 0.3), axis=1),
        "k2": rng.normal(1, 0.1, (b, n, 3)),
    }
    for attitude_only in (False, True):
        batch = mt.score_batch(series, 2.0, attitude_only)
        for i in range(b):
            alone = mt.score({k: (v if k == "t" else v[i]) for k, v in series.items()}, 2.0, attitude_only)
            assert set(alone) == set(batch)
            for k, v in alone.items():
                assert float(batch[k][i]) == pytest.approx(v, rel=1e-12, abs=1e-12, nan_ok=True), k
