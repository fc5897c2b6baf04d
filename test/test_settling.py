"""GA-STSMC gain laws: the paper's monotone eq. 36, and Shtessel et al. 2012, which settles.

The closed-loop checks fly the shipped 40 s scenarios ``hover_noise_40s`` (helix_noise-level
odometry noise), ``yaw_ramp`` (constant yaw rate) and ``circle`` (a tilt turning at a
constant rate) with ``bounded+shtessel`` (the gain-law overlay on ``bounded``) and the PID position law (Table-3-like baseline
gains), so what is measured is the attitude gain law and not the position law's own noise
gain (``docs/controllers.md``, "Adaptation that settles").
"""

import numpy as np
import pytest

from hexrotor_control.laws.ga_stsmc import GaStsmc
from hexrotor_control.laws.loops import LoopConfig
from hexrotor_control.laws.params import ParameterError
from hexrotor_control.runner.run import simulate
from hexrotor_sim.scenarios.schema import load

RNG = np.random.default_rng(11)
DT = 0.004


def _step(law: GaStsmc, s: np.ndarray) -> None:
    """One update whose sliding variable is exactly ``s`` (c3 e with e = s / c3, no rates)."""
    z = np.zeros(3)
    law.update(DT, s / law.c3, z, z, z, z)


def test_paper_law_is_monotone_and_unchanged():
    law = GaStsmc()  # the paper set: eq. 36 as read
    assert law.adaptation == "paper" and law.standard_integral is False
    k1, k2 = law.k1.copy(), law.k2.copy()
    for _ in range(2000):
        s = RNG.normal(scale=0.03, size=3)
        _step(law, s)
        outside = np.abs(law.sliding_surface) > 0.01
        np.testing.assert_allclose(law.k1, np.where(outside, k1 + 4.0 * DT, k1), rtol=1e-12)  # gamma1 = 4 while |s| > delta
        np.testing.assert_allclose(law.k2, np.maximum(k2 + 6.0 * DT * np.abs(law.sliding_surface), 1.05 * law.k1**2 / 4), rtol=1e-12)
        assert np.all(law.k1 >= k1) and np.all(law.k2 >= k2)  # never decreases
        k1, k2 = law.k1.copy(), law.k2.copy()
    np.testing.assert_array_equal(law.dead_band, 0.01)  # noise_gain = 0: the fixed delta


def test_shtessel_law_rises_outside_and_falls_inside_the_dead_band():
    p = {"adaptation": "shtessel2012", "integral_form": "standard", "delta": 0.05, "k1_min": 1.0, "shtessel_rate": 4.0, "shtessel_epsilon": 1.25}
    law = GaStsmc(p)
    for _ in range(250):  # 1 s outside: k1 rises at the rate
        _step(law, np.full(3, 0.2))
    np.testing.assert_allclose(law.k1, 2.0 + 4.0 * 250 * DT, rtol=1e-9)
    np.testing.assert_allclose(law.k2, np.maximum(2 * 1.25 * law.k1, 1.05 * law.k1**2 / 4), rtol=1e-12)
    for _ in range(1000):  # 4 s inside: k1 falls to k1_min and stays near it (eta pushes it back over)
        _step(law, np.full(3, 0.01))
    assert np.all(law.k1 <= 1.0 + 4.0 * DT) and np.all(law.k1 >= 1.0 - 4.0 * DT)
    with pytest.raises(ValueError, match="integral_form"):
        GaStsmc({"adaptation": "shtessel2012"})  # the paper's k2(t) int sgn(s) would rescale the stored estimate
    with pytest.raises(ParameterError, match="ga_stsmc.adaptation"):
        GaStsmc({"adaptation": "utkin"})


def test_dead_band_estimates_the_noise_on_s():
    law = GaStsmc({"noise_gain": 3.0, "noise_window": 1.0, "delta": 0.01}, batch=1)
    sigma = np.array([0.02, 0.05, 0.1])
    for _ in range(5000):
        _step_batch = RNG.normal(size=3) * sigma
        z = np.zeros((1, 3))
        law.update(DT, (_step_batch / law.c3)[None], z, z, z, z)
    np.testing.assert_allclose(law.dead_band[0], 0.01 + 3.0 * sigma, rtol=0.15)


def _fly(name: str, params: str = "bounded+shtessel"):
    return simulate(load(name), LoopConfig.from_file(params, "pid", "ga_stsmc"))


def _growth(series: dict, last: float = 30.0) -> float:
    t = series["t"]
    i0 = np.searchsorted(t, t[-1] - last)
    return float(max((series["k1"][-1] / series["k1"][i0]).max(), (series["k2"][-1] / series["k2"][i0]).max()))


def assert_settles(run) -> None:  # noqa: ANN001
    """Settled: k1, k2 grow < 25 % over the last 30 s, rotors saturated < 5 %, attitude error < 2 deg."""
    assert run.ok, run.status
    s = run.series
    assert _growth(s) < 1.25  # k1, k2 grow by less than 25 % over the last 30 s
    assert run.metrics["rotor_saturated_frac"] < 0.05
    tail = s["t"] >= 10.0
    tracked = np.degrees(np.abs((s["euler"] - s["setpoint_filtered"] + np.pi) % (2 * np.pi) - np.pi))[tail]
    assert tracked.max() < 2.0  # attitude error against the setpoint the law tracks (the command filter's output)
    assert max(run.metrics[f"att_rms_{a}_deg"] for a in ("roll", "pitch", "yaw")) < 2.0  # and against the raw setpoint


@pytest.mark.parametrize("name", ["hover_noise_40s", "yaw_ramp", "circle"])
def test_shtessel_gains_settle_at_constant_rate_and_under_noise(name):
    assert_settles(_fly(name))


SLOWER_TA_SMRC = """
/**/position_node:
  ros__parameters:
    ta_smrc: {a: [2.0, 2.0, 2.0], c1: [3.0, 3.0, 3.0], c2: [1.0, 1.0, 1.0]}
"""


@pytest.mark.parametrize("name", ["hover_noise_40s", "yaw_ramp", "circle"])
def test_proposed_pair_settles_with_a_slower_position_law(name, tmp_path):
    """The same checks for TA-SMRC + GA-STSMC on preset ``settling`` with a lower TA-SMRC local gain (a test overlay, not a preset).

    Under ``bounded``'s TA-SMRC gains the noisy hover saturates the rotors whatever the gain
    law (``docs/controllers.md``, "No limit cycles": a gain choice, the tuner's).
    """
    overlay = tmp_path / "slower.yaml"
    overlay.write_text(SLOWER_TA_SMRC)
    run = simulate(load(name), LoopConfig.from_file(f"settling+{overlay}", "ta_smrc", "ga_stsmc"))
    assert_settles(run)
    assert run.metrics["limit_cycle"] == 0.0


@pytest.mark.parametrize("name", ["hover_noise_40s", "yaw_ramp", "circle"])
def test_proposed_pair_settles_with_the_tuned_preset(name):
    """The same checks with the shipped ``tuned`` overlay of TA-SMRC + GA-STSMC (hexrotor-tune's, with the yaw rate feed-forward)."""
    run = simulate(load(name), LoopConfig.from_file("tuned", "ta_smrc", "ga_stsmc"))
    assert_settles(run)
    assert run.metrics["limit_cycle"] == 0.0


def test_paper_law_keeps_growing_in_the_same_hover():
    run = _fly("hover_noise_40s", "bounded")
    assert run.ok
    assert _growth(run.series) > 2.0  # the monotone law: noise keeps |s| above delta


def test_presets_layer_with_plus():
    from hexrotor_control.laws.params import config_path, preset_paths

    assert preset_paths("bounded+shtessel") == [config_path(n) for n in ("paper", "bounded", "shtessel")]
    assert preset_paths("settling") == [config_path(n) for n in ("paper", "bounded", "shtessel", "governor")]
    cfg = LoopConfig.from_file("bounded+governor")
    assert cfg.position_groups["governor"]["enabled"] and cfg.attitude_groups["ga_stsmc"]["adaptation"] == "paper"
    assert LoopConfig.from_file("paper").position_groups["governor"]["enabled"] is False  # the paper as read
    with pytest.raises(FileNotFoundError):
        preset_paths("bounded+nothing_of_that_name")


def test_linear_gain_and_acceleration_feedforward_act_as_stated():
    from hexrotor_control.laws.command_filter import CommandFilter

    eta, omega, eta_d, rate_d, acc_d = (RNG.normal(scale=0.2, size=3) for _ in range(5))
    sp, cp, st, ct = np.sin(eta[0]), np.cos(eta[0]), np.sin(eta[1]), np.cos(eta[1])
    r_inv = np.array([[1.0, 0.0, -st], [0.0, cp, sp * ct], [0.0, -sp, cp * ct]])  # the term in Euler-angle units, to the body by R^-1
    for kinematics, to_body in (("euler_rates", r_inv), ("body_rates", np.eye(3))):
        plain, linear = GaStsmc({"kinematics": kinematics}), GaStsmc({"linear_gain": 7.0, "kinematics": kinematics})
        tau0 = plain.update(DT, eta, omega, eta_d, rate_d, acc_d)
        tau1 = linear.update(DT, eta, omega, eta_d, rate_d, acc_d)
        np.testing.assert_allclose(tau1 - tau0, -linear.inertia * (to_body @ (7.0 * linear.sliding_surface)), rtol=1e-12, atol=1e-15)
    full, half = CommandFilter(DT), CommandFilter(DT, {"acceleration_feedforward": 0.5})
    for r in (np.zeros(3), np.full(3, 0.3), np.full(3, 0.3)):
        a, b = full.update(r), half.update(r)
        np.testing.assert_array_equal(a[0], b[0])
        np.testing.assert_array_equal(a[1], b[1])
        np.testing.assert_allclose(b[2], 0.5 * a[2], rtol=1e-15)
    assert np.abs(a[2]).max() > 0  # the step moved the filter
