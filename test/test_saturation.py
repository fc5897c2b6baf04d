"""TA-SMRC under the tilt limit: the reference governor, and the limit-cycle check (docs/metrics.md)."""

import copy

import numpy as np
import pytest
import yaml

from hexrotor_control.laws.loops import LoopConfig
from hexrotor_control.laws.trajectory import ReferenceGovernor
from hexrotor_control.laws.types import PositionReference
from hexrotor_control.runner.batch import simulate_batch
from hexrotor_control.runner.run import simulate
from hexrotor_sim import metrics as mt
from hexrotor_sim.scenarios.schema import from_dict, load, scenario_dir

H = 0.02


def _figure8(t: float) -> PositionReference:
    w = 0.6
    return PositionReference(
        np.array([1.5 * np.sin(w * t), 0.75 * np.sin(2 * w * t), 0.0]),
        np.array([1.5 * w * np.cos(w * t), 1.5 * w * np.cos(2 * w * t), 0.0]),
        np.array([-1.5 * w * w * np.sin(w * t), -3.0 * w * w * np.sin(2 * w * t), 0.0]),
    )


def test_governor_off_is_the_reference_and_on_is_transparent_from_the_reference():
    ref = _figure8(0.0)
    off = ReferenceGovernor()
    assert off(H, np.zeros(3), np.zeros(3), ref) is ref  # the paper set: untouched
    gov = ReferenceGovernor({"enabled": True})
    for k in range(200):  # the vehicle starts on the reference: offset 0, the law sees p_d itself
        r = _figure8(k * H)
        out = gov(H, r.position, r.velocity, r)
        for a, b in ((out.position, r.position), (out.velocity, r.velocity), (out.acceleration, r.acceleration)):
            np.testing.assert_array_equal(a, b)


def test_governor_starts_at_the_vehicle_and_joins_within_its_limits():
    p = {"enabled": True, "accel_xy": 2.0, "accel_z": 1.5, "speed_max": 3.0}
    gov = ReferenceGovernor(p)
    p0, v0 = np.array([-3.0, 5.0, -1.0]), np.zeros(3)  # the position scenario's start: 5.9 m and 1 m/s off
    outs, refs = [], []
    for k in range(int(12 / H)):
        r = _figure8(k * H)
        out = gov(H, p0 if k == 0 else outs[-1].position, v0 if k == 0 else outs[-1].velocity, r)
        outs.append(out)
        refs.append(r)
    np.testing.assert_allclose(outs[0].position, p0)
    np.testing.assert_allclose(outs[0].velocity, v0)
    rel_acc = np.array([o.acceleration - r.acceleration for o, r in zip(outs, refs)])
    assert np.abs(rel_acc[:, :2]).max() <= 2.0 + 1e-12 and np.abs(rel_acc[:, 2]).max() <= 1.5 + 1e-12
    offset = np.array([o.position - r.position for o, r in zip(outs, refs)])
    rel_vel = np.array([o.velocity - r.velocity for o, r in zip(outs, refs)])
    assert np.abs(rel_vel).max() <= 3.0 + 1e-9
    # it joins: no overshoot beyond a centimetre past the reference on any axis, and done by 8 s
    for i in range(3):
        assert (-np.sign(offset[0, i]) * offset[:, i]).max() < 0.01
    assert np.abs(offset[int(8 / H) :]).max() < 1e-3


def _fly(name: str, preset: str, pair=("ta_smrc", "ga_stsmc")):
    return simulate(load(name), LoopConfig.from_file(preset, *pair))


def test_start_mismatch_no_metre_scale_overshoot_with_the_governor():
    without, with_ = _fly("figure8_start_mismatch", "bounded"), _fly("figure8_start_mismatch", "settling")
    assert without.ok and with_.ok
    tilt = {k: mt.tilt_limit_fraction(r.series["setpoint"], slice(None)) for k, r in (("without", without), ("with", with_))}
    assert without.metrics["pos_max_all_norm"] > 0.7 and tilt["without"] > 0.1  # the overshoot without the governor, tilt pinned
    assert with_.metrics["pos_max_all_norm"] < 0.45 and tilt["with"] < 0.03
    # the paper's position scenario: x went past the reference by 2 m (to 3 m at 2.2 s); now by centimetres
    pos_without, pos_with = _fly("position", "bounded"), _fly("position", "settling")
    assert pos_without.metrics["pos_overshoot_x"] > 1.5 and pos_with.metrics["pos_overshoot_x"] < 0.1
    assert pos_with.metrics["limit_cycle"] == 0.0 and pos_without.metrics["limit_cycle"] == 1.0


def test_governed_batch_equals_single_runs():
    base = yaml.safe_load((scenario_dir() / "robustness" / "figure8_start_mismatch.yaml").read_text())
    samples = []
    for i, (pos, noise) in enumerate([([0.0, 0.0, 0.0], 0.0), ([0.4, -0.3, 0.1], 0.01)]):
        d = copy.deepcopy(base)
        d.update(name=f"s{i}", duration=4.0, initial_state={"position": pos}, odometry_noise={"angular_velocity": noise, "velocity": noise, "seed": 3})
        samples.append(from_dict(d))
    cfg = LoopConfig.from_file("settling")
    for single, batched in zip((simulate(sc, cfg) for sc in samples), simulate_batch(samples, cfg)):
        for key in ("position", "rotor_cmd", "force", "k1"):
            np.testing.assert_allclose(batched.series[key], single.series[key], rtol=0, atol=1e-9)


@pytest.mark.parametrize(
    ("name", "pair", "cycles"),
    [
        ("helix", ("ta_smrc", "ga_stsmc"), False),
        ("helix", ("smc", "smc"), True),
        ("helix", ("pid", "pid"), False),
        ("attitude", ("ta_smrc", "ga_stsmc"), False),
    ],
)
def test_limit_cycle_check(name, pair, cycles):
    run = _fly(name, "bounded", pair)
    assert bool(run.metrics["limit_cycle"]) is cycles, {k: run.metrics[k] for k in ("tilt_limit_frac", "rotor_sat_after_frac", "att_osc_amp_deg")}


def test_dominant_oscillation_tells_a_cycle_from_noise():
    t = np.arange(0, 8, 0.004)
    rng = np.random.default_rng(0)
    cycle = 5.0 * np.sin(2 * np.pi * 1.5 * t)
    noise = rng.normal(scale=5.0 / np.sqrt(2), size=t.size)  # the same RMS, broadband
    amp, f = mt.dominant_oscillation(t, np.stack([cycle, noise]))
    assert amp[0] == pytest.approx(5.0, rel=0.05) and f[0] == pytest.approx(1.5, abs=0.15)
    assert amp[1] < 1.5  # white noise: only the power near its peak bin counts (at most 20 Hz x 0.45 of 125 Hz)
    decaying = np.stack([cycle * np.exp(-t), np.zeros_like(t), np.zeros_like(t)], axis=-1)
    assert mt.sustained_oscillation(t, decaying, slice(None))[0] < 0.5  # gone in the second half
    assert mt.limit_cycle(np.nan, np.nan, 3.5) and not mt.limit_cycle(0.0, 0.1, 2.0)
    for_good = np.r_[np.zeros(100), np.ones(t.size - 100)]  # a rotor lost: saturated from then on
    bouts = (np.sin(2 * np.pi * 1.0 * t) > 0.3).astype(float)  # saturated in every period of a 1 Hz cycle
    rates = [mt.onsets_per_second(t, x, slice(None)) for x in (for_good, bouts)]
    assert rates[0] < 0.2 and rates[1] == pytest.approx(1.0, abs=0.15)
    assert not mt.limit_cycle(0.0, 0.9, 0.1, rates[0]) and mt.limit_cycle(0.0, 0.3, 0.1, rates[1])


@pytest.mark.slow
def test_governor_and_shtessel_law_same_in_the_node_graph(ros_context, tmp_path):
    pytest.importorskip("rclpy")
    from hexrotor_control.tools.bringup.composed import InProcessGraph
    from hexrotor_control.tools.bringup.monitoring import score
    from hexrotor_control.tools.bringup.spec import GraphSpec

    d = yaml.safe_load((scenario_dir() / "robustness" / "figure8_start_mismatch.yaml").read_text())
    d.update(duration=2.0, odometry_noise={"angular_velocity": 0.01, "seed": 5})  # the noise makes the dead band estimate work
    path = tmp_path / "figure8_short.yaml"
    path.write_text(yaml.safe_dump(d))
    spec = GraphSpec(str(path), "ta_smrc", "ga_stsmc", "settling")
    graph = InProcessGraph([spec], ros_context, "events")
    try:
        assert graph.spin_until_done(timeout=300)
        (res,) = [score(m, s) for m, s in zip(graph.monitors, [spec])]
    finally:
        graph.close()
    runner = simulate(load(path), LoopConfig.from_file("settling", "ta_smrc", "ga_stsmc"))
    assert len(res.series["t"]) == len(runner.series["t"]) == 500
    np.testing.assert_allclose(res.series["position"], runner.series["position"], atol=1e-9)
    np.testing.assert_allclose(res.series["k1"], runner.series["k1"], atol=1e-9)
    assert np.ptp(runner.series["k1"]) > 0  # the gain law acted
