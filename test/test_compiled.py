"""The closed loop compiled end to end (runner/compiled.py) equals the Python loop it replaces, sample for sample, to the last bit."""

import math

import numpy as np
import pytest

from hexrotor_control.laws.loops import LoopConfig
from hexrotor_control.runner.batch import simulate_batch
from hexrotor_control.runner.campaign_spec import load_campaign
from hexrotor_control.runner.compiled import supported
from hexrotor_control.runner.run import simulate
from hexrotor_sim.scenarios.schema import from_dict, load

PAIRS = [("ta_smrc", "ga_stsmc"), ("smc", "smc"), ("pid", "pid")]


def assert_same(a, b) -> None:  # noqa: ANN001
    """Two runs: the same status, every series bit for bit (NaN where NaN) and the same metrics."""
    assert a.status == b.status
    assert a.series.keys() == b.series.keys()
    for k in a.series:
        np.testing.assert_array_equal(a.series[k], b.series[k], err_msg=k, strict=True)
    assert a.metrics.keys() == b.metrics.keys()
    for k, v in a.metrics.items():
        assert v == b.metrics[k] or (math.isnan(v) and math.isnan(b.metrics[k])), k


@pytest.fixture(scope="module")
def campaign_samples():
    """Samples of the shipped campaign: noise, plant errors, wind, and one with its rotor fault at 5 s."""
    camp = load_campaign("helix_uncertainty")
    samples = [camp.scenario(i) for i in range(20)]
    faulty = [s for s in samples if s.faults]
    assert faulty and all(s.odometry_noise.position > 0 for s in samples)
    return [samples[0], samples[1], faulty[0]]


@pytest.mark.parametrize("pair", PAIRS)
def test_compiled_runner_equals_python_runner(pair, campaign_samples):
    cfg = LoopConfig.from_file("bounded", *pair)
    for sc in campaign_samples:
        assert_same(simulate(sc, cfg, duration=6.0, compiled=True), simulate(sc, cfg, duration=6.0, compiled=False))


@pytest.mark.parametrize(("preset", "scenario"), [("governor", "helix"), ("shtessel", "helix"), ("paper", "robustness/helix_rotor1_fail_realloc")])
def test_compiled_runner_equals_python_runner_with_governor_adaptation_and_reallocation(preset, scenario):
    sc = load(scenario)
    cfg = LoopConfig.from_file(preset, "ta_smrc", "ga_stsmc")
    assert_same(simulate(sc, cfg, duration=4.0, compiled=True), simulate(sc, cfg, duration=4.0, compiled=False))


@pytest.mark.parametrize("pair", PAIRS)
def test_compiled_batch_equals_python_batch(pair, campaign_samples):
    cfg = LoopConfig.from_file("bounded", *pair)
    short = [sc.model_copy(update={"duration": 6.0}) for sc in campaign_samples]
    for a, b in zip(simulate_batch(short, cfg, compiled=True), simulate_batch(short, cfg, compiled=False)):
        assert_same(a, b)


def test_inputs_shared_between_configurations_give_the_same_batches(campaign_samples):
    """A campaign's pairs fly the same scenarios: the second reuses the first's disturbances, noise and references."""
    short = [sc.model_copy(update={"duration": 3.0}) for sc in campaign_samples]
    shared: dict = {}
    kept = []
    for pair in PAIRS[:2]:
        cfg = LoopConfig.from_file("bounded", *pair)
        for a, b in zip(simulate_batch(short, cfg, shared=shared), simulate_batch(short, cfg)):
            assert_same(a, b)
        kept.append(len(shared))
    assert kept[0] == kept[1] > 1  # the second pair flew the first's stretches


def test_a_campaigns_few_metrics_are_the_full_scorings():
    from hexrotor_control.runner.campaign import KEPT

    sc = load("helix").model_copy(update={"duration": 3.0})
    for pair in PAIRS:
        cfg = LoopConfig.from_file("bounded", *pair)
        few, every = simulate_batch([sc, sc], cfg, metrics=KEPT)[0].metrics, simulate_batch([sc, sc], cfg)[0].metrics
        assert set(KEPT) <= set(few) < set(every)
        assert all(few[k] == every[k] or (math.isnan(few[k]) and math.isnan(every[k])) for k in few)


@pytest.mark.parametrize("name", ["attitude", "position_point_mass", "attitude_rotational_only"])
def test_compiled_equals_python_on_attitude_only_and_section_models(name):
    sc = load(name)
    for pair in [("ta_smrc", "ga_stsmc"), ("pid", "pid")]:
        cfg = LoopConfig.from_file("paper", *pair)
        assert_same(simulate(sc, cfg, duration=3.0, compiled=True), simulate(sc, cfg, duration=3.0, compiled=False))
        short = [sc.model_copy(update={"duration": 2.0})] * 2
        for a, b in zip(simulate_batch(short, cfg, compiled=True), simulate_batch(short, cfg, compiled=False)):
            assert_same(a, b)


def test_compiled_equals_python_with_the_yaw_rate_feedforward():
    """``command_filter.rate_feedforward`` (the yaw_feedforward overlay) on a reference that yaws: single and batched, with noise."""
    cfg = LoopConfig.from_file("settling+yaw_feedforward", "ta_smrc", "ga_stsmc")
    assert tuple(cfg.attitude_groups["command_filter"]["rate_feedforward"]) == (0.0, 0.0, 1.0)
    sc = load("validate/hover_steps").model_copy(update={"duration": 6.5})
    assert_same(simulate(sc, cfg, compiled=True), simulate(sc, cfg, compiled=False))
    camp = load_campaign("train")
    first = next(f for name, f, *_ in camp.bases if name == "train/hover_yaw")
    short = [camp.scenario(first + i).model_copy(update={"duration": 6.5}) for i in range(2)]
    for a, b in zip(simulate_batch(short, cfg, compiled=True), simulate_batch(short, cfg, compiled=False)):
        assert_same(a, b)


def test_compiled_equals_python_with_the_rotor_limits_lifted():
    """The mixer and the thrust limit on the controllers' airframe with ``rotor_speed_max``, and the bounded solver's conditioning."""
    fast = {"rotor_speed_max": 5000.0}
    for name, pair in [("position_rotors_unbounded", ("ta_smrc", "ga_stsmc")), ("attitude_rotors_unbounded", (None, "ga_stsmc"))]:
        cfg = LoopConfig.from_trees({**fast, "controller": pair[0] or "ta_smrc"}, {**fast, "controller": pair[1]})
        sc = load(name)
        assert_same(simulate(sc, cfg, duration=2.0, compiled=True), simulate(sc, cfg, duration=2.0, compiled=False))


def test_divergence_ends_the_same_tick_with_the_same_status():
    storm = {"name": "storm", "duration": 5.0, "reference": {"kind": "position", "position": [0, 0, 0]}}
    sc = from_dict({**storm, "disturbance": {"acceleration": ["200*sin(t)", 0, 0]}})
    cfg = LoopConfig.from_file("bounded")
    a, b = simulate(sc, cfg, compiled=True), simulate(sc, cfg, compiled=False)
    assert not a.ok and a.status.startswith("diverged at t=")
    assert a.series["rotor_saturated"].any()  # the mixer's bounded solver flew too
    assert_same(a, b)
    calm = from_dict({**storm, "disturbance": {"acceleration": ["0.1*sin(t)", 0, 0]}})
    for x, y in zip(simulate_batch([calm, sc, calm], cfg, compiled=True), simulate_batch([calm, sc, calm], cfg, compiled=False)):
        assert_same(x, y)
    assert [r.ok for r in simulate_batch([calm, sc], cfg)] == [True, False]


def test_supported_is_the_rule_for_the_compiled_path():
    sc = load("helix")
    cfg = LoopConfig.from_file("bounded")
    assert supported([sc], cfg) is None
    cfg.position["controller"] = "lqr"  # a law without a kernel in the loop: the Python loop flies it
    assert "lqr" in supported([sc], cfg)


@pytest.mark.parametrize("batch, ticks", [(5, 300), (1, 300)])
def test_derived_errors_are_numpys_to_the_bit_and_in_its_layouts(batch, ticks):
    """derive_series' compiled pass (Euler angles, attitude and position errors of a recorder's views) gives numpy's bits and memory layouts."""
    from hexrotor_control.runner.run import _errors
    from hexrotor_sim.plant.rotation import quat_to_euler_batch

    rng = np.random.default_rng(4)
    big = {"state": rng.normal(size=(ticks, batch, 13)), "ref": rng.normal(size=(ticks, batch, 6)), "setpoint": 10.0 * rng.normal(size=(ticks, batch, 4))}
    big["state"][:, :, 6:10] /= np.linalg.norm(big["state"][:, :, 6:10], axis=-1, keepdims=True)
    big["setpoint"][:3, :, 0], big["setpoint"][3:6, :, 1], big["setpoint"][6:9, :, 2] = np.pi, -np.pi, 1e300  # wrap at the edges, huge
    big["setpoint"][9, 0, 0], big["setpoint"][10, 0, 1], big["state"][11, 0, 2], big["ref"][12, 0, 0] = np.nan, np.inf, np.nan, -np.inf
    state, ref, setpoint = (big[k].swapaxes(0, 1) for k in ("state", "ref", "setpoint"))  # as Recorder.derived hands them over
    with np.errstate(all="ignore"):
        euler = quat_to_euler_batch(np.ascontiguousarray(state[..., 6:10]).reshape(-1, 4)).reshape(batch, ticks, 3)
        expected = (euler, (euler - setpoint[..., :3] + np.pi) % (2 * np.pi) - np.pi, state[..., 0:3] - ref[..., :3])
        got = _errors(state, ref, setpoint)
    for name, a, b in zip(("euler", "att_error", "pos_error"), expected, got):
        assert a.strides == b.strides, name  # the same layout: reductions over time add in the same order
        np.testing.assert_array_equal(a.view(np.int64), b.view(np.int64), err_msg=name)
