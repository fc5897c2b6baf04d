import math

import numpy as np
import pytest

from hexrotor_control.laws.attitude_calculation import AttitudeCalculation, force_from_attitude
from hexrotor_control.laws.command_filter import CommandFilter
from hexrotor_control.laws.ga_stsmc import GaStsmc
from hexrotor_control.laws.loops import LoopConfig
from hexrotor_control.laws.mixer import Mixer
from hexrotor_control.laws.params import ParameterError
from hexrotor_control.laws.ta_smrc import TaSmrc
from hexrotor_control.laws.types import PositionReference
from hexrotor_sim.plant.airframe import Airframe

AF = Airframe()


@pytest.mark.parametrize("eps", [1e-9, 0.01, 2.0])
@pytest.mark.parametrize("mag", [0.0, 1e-300, 1e-12, 1e-6, 0.3, 50.0, 1e6])
def test_ta_smrc_finite_everywhere(eps, mag):
    law = TaSmrc({"singularity_eps": eps})
    for sign in (1.0, -1.0):
        e = np.full(3, sign * mag)
        for de in (np.zeros(3), np.array([0.5, -3.0, 1e3])):
            ref = PositionReference(np.zeros(3), np.zeros(3), np.zeros(3))
            u = law.update(0.02, e, de, ref)
            assert np.all(np.isfinite(u)), (eps, mag, de, u)
            assert np.all(np.isfinite(law.disturbance_estimate))


def test_ta_smrc_exactly_zero_error_gives_hover_force():
    law = TaSmrc()
    u = law.update(0.02, np.zeros(3), np.zeros(3), PositionReference())
    np.testing.assert_array_equal(u, [0.0, 0.0, 9.8])


def test_ta_smrc_blend_is_c1():
    law = TaSmrc({"singularity_eps": 0.05})
    eps = 0.05
    for x in (eps * (1 - 1e-9), eps * (1 + 1e-9)):
        phi, dphi = law.terminal(np.array([x, -x, 0.0]))
        assert phi[0] == pytest.approx(eps**0.6, rel=1e-6)
        assert dphi[0] == pytest.approx(0.6 * eps**-0.4, rel=1e-6)
        assert phi[1] == pytest.approx(-phi[0])


@pytest.mark.parametrize(
    "params, horizon, tol",
    # with the paper's eps the fractional reaching term rejects most of d by itself, S stays
    # tiny and d_hat creeps (docs/controllers.md); with the bounded blend it converges fast
    [({}, 150.0, 5e-3), ({"singularity_eps": 2.0, "reaching_eps": 5.0}, 30.0, 1e-4)],
)
def test_ta_smrc_estimate_converges_to_constant_disturbance(params, horizon, tol):
    d = np.array([0.8, -0.5, 1.2])  # m/s^2
    law = TaSmrc(params)
    p, v, dt = np.zeros(3), np.zeros(3), 0.02
    ref = PositionReference()
    for _ in range(int(horizon / dt)):
        u = law.update(dt, p, v, ref)
        a = u - np.array([0, 0, 9.8]) + d  # ideal double integrator, force held over dt
        p, v = p + v * dt + 0.5 * a * dt * dt, v + a * dt
    np.testing.assert_allclose(law.disturbance_estimate, d, atol=tol)
    assert np.abs(p).max() < 1e-3


def _attitude_sim(law, dt=0.004, t_end=6.0, target=(0.2, -0.1, 0.3), dist=(0.5, -0.3, 0.2)):
    """Decoupled rigid-body axes under constant angular-acceleration disturbance."""
    eta, w = np.zeros(3), np.zeros(3)
    inertia = np.array(AF.inertia)
    hist = []
    for _ in range(int(t_end / dt)):
        tau = law.update(dt, eta, w, np.array(target), np.zeros(3), np.zeros(3))
        acc = tau / inertia + np.array(dist)
        eta, w = eta + w * dt + 0.5 * acc * dt * dt, w + acc * dt
        hist.append((law.k1.copy(), law.k2.copy(), np.abs(law.sliding_surface).copy()))
    return eta, hist


def test_ga_stsmc_k1_stops_once_s_inside_delta_and_k2_invariant():
    law = GaStsmc({"delta": 0.05})
    eta, hist = _attitude_sim(law)
    k1 = np.array([h[0] for h in hist])
    k2 = np.array([h[1] for h in hist])
    s = np.array([h[2] for h in hist])
    assert np.all(k2 > k1**2 / 4), "k2 > k1^2/4 must hold throughout"
    grew = np.diff(k1, axis=0) > 0
    # k1 grows exactly on the steps where |s| > delta, and not otherwise
    np.testing.assert_array_equal(grew, s[1:] > 0.05)
    # once converged, |s| stays inside delta and k1 is constant
    tail = slice(len(hist) // 2, None)
    assert s[tail].max() < 0.05
    assert np.ptp(k1[tail], axis=0).max() == 0.0
    np.testing.assert_allclose(eta, [0.2, -0.1, 0.3], atol=1e-3)


def test_ga_stsmc_no_windup_while_frozen():
    law = GaStsmc()
    law.freeze_adaptation(True)
    for _ in range(1000):
        law.update(0.004, np.ones(3), np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3))
    np.testing.assert_array_equal(law.k1, 2.0)
    np.testing.assert_array_equal(law.integral, 0.0)


def test_attitude_calculation_round_trip():
    calc = AttitudeCalculation(AF.mass, AF.gravity, AF.max_thrust)
    rng = np.random.default_rng(3)
    for _ in range(200):
        u = rng.uniform([-3, -3, 6], [3, 3, 14])
        yaw = rng.uniform(-math.pi, math.pi)
        sp = calc(u, yaw)
        assert not sp.saturated
        back = force_from_attitude(sp.roll, sp.pitch, sp.yaw, sp.thrust, AF.mass)
        np.testing.assert_allclose(back, u, atol=1e-12)


def test_attitude_calculation_limits():
    calc = AttitudeCalculation(AF.mass, AF.gravity, AF.max_thrust, {"tilt_max_deg": 30.0})
    sp = calc(np.array([50.0, 0.0, 9.8]), 0.0)
    assert sp.saturated and sp.pitch == pytest.approx(math.radians(30.0))
    sp = calc(np.array([0.0, 0.0, -5.0]), 0.0)  # asks to be pulled down
    assert sp.saturated and sp.thrust == pytest.approx(0.1 * AF.mass * AF.gravity) and sp.roll == 0 and sp.pitch == 0
    sp = calc(np.array([0.0, 0.0, 1e3]), 0.0)
    assert sp.saturated and sp.thrust == pytest.approx(0.85 * AF.max_thrust)
    with pytest.raises(ValueError):
        calc(np.array([np.nan, 0, 9.8]), 0.0)


def test_mixer_exact_inside_range_and_prioritised_outside():
    mix = Mixer(AF)
    t, tau = AF.mass * AF.gravity, np.array([0.1, -0.05, 0.01])
    w = mix.mix(t, tau)
    np.testing.assert_allclose(AF.allocation_matrix @ w**2, [t, *tau], rtol=1e-9)
    assert not mix.saturated
    # huge yaw request: thrust and roll/pitch are kept exactly, yaw is cut
    w = mix.mix(t, np.array([0.1, -0.05, 5.0]))
    wr = AF.allocation_matrix @ w**2
    assert mix.saturated
    np.testing.assert_allclose(wr[:3], [t, 0.1, -0.05], rtol=1e-6)
    assert 0 < wr[3] < 5.0
    assert np.all(w <= AF.rotor_speed_max + 1e-9) and np.all(w >= 0)


def test_mixer_reallocates_over_five_rotors():
    eff = np.array([0, 1, 1, 1, 1, 1.0])
    t, tau = AF.mass * AF.gravity, np.array([0.05, 0.02, 0.0])
    mix = Mixer(AF, reallocate=True)
    mix.set_efficiency(eff)
    w = mix.mix(t, tau)
    assert w[0] == 0.0
    got = AF.allocation_matrix @ (eff * w**2)
    # thrust, roll and pitch are met over the five working rotors; yaw is what a PNPNPN
    # hexarotor gives up after a rotor loss (it cannot be held independently)
    np.testing.assert_allclose(got[:3], [t, *tau[:2]], rtol=1e-5)
    assert mix.saturated and abs(got[3]) < 0.01
    # without re-allocation, the nominal inverse loses thrust and torque balance
    naive = Mixer(AF, reallocate=False)
    naive.set_efficiency(eff)
    got_naive = AF.allocation_matrix @ (eff * naive.mix(t, tau) ** 2)
    assert abs(got_naive[0] - t) > 0.1 * t


def test_command_filter_tracks_and_unwraps_yaw():
    f = CommandFilter(0.004, {"natural_frequency": 30.0})
    f.reset(np.array([0.0, 0.0, 3.1]))
    for _ in range(500):
        x, v, a = f.update(np.array([0.3, -0.2, -3.1]))  # yaw target just across +-pi
    np.testing.assert_allclose(x, [0.3, -0.2, -3.1], atol=1e-9)
    assert abs(v).max() < 1e-6


def test_command_filter_rate_feedforward_removes_the_ramp_lag_on_its_axes_only():
    """A yaw ramp at 0.5 rad/s, a setpoint every 20 ms (5 filter ticks): the plain filter lags by 2 zeta / wn x rate,
    with ``rate_feedforward`` on yaw the error against the held setpoint is within half a setpoint step; roll and
    pitch (0) are the plain filter's bit for bit, and the setpoints before the filter starts are not a rate."""
    wn, rate, period = 30.0, 0.5, 0.02
    plain = CommandFilter(0.004, {"natural_frequency": wn}, input_period=period)
    ff = CommandFilter(0.004, {"natural_frequency": wn, "rate_feedforward": [0.0, 0.0, 1.0]}, input_period=period)
    ff.new_input(np.zeros(3))  # a loop's default setpoint before the first real one: no rate from it
    lag_plain, lag_ff, rate_ff, acc_plain, acc_ff = [], [], [], [], []
    for k in range(200):  # 4 s
        r = np.array([0.1 * np.sin(k * period), -0.2, 0.4 + rate * k * period])
        ff.new_input(r)
        for _ in range(5):
            xp, vp, ap = plain.update(r)
            xf, vf, af = ff.update(r)
            if k == 0:
                np.testing.assert_array_equal(xf, xp)  # the first setpoint: no rate yet
            np.testing.assert_array_equal(xf[:2], xp[:2])
            np.testing.assert_array_equal(vf[:2], vp[:2])
            np.testing.assert_array_equal(af[:2], ap[:2])
            if k > 50:
                lag_plain.append(r[2] - xp[2])
                lag_ff.append(r[2] - xf[2])
                rate_ff.append(vf[2])
                acc_plain.append(ap[2])
                acc_ff.append(af[2])
    assert abs(np.mean(lag_plain) - 2.0 / wn * rate) < 0.05 * 2.0 / wn * rate  # the plain filter's ramp lag, 2 zeta/wn x rate
    assert np.abs(lag_ff).max() <= 0.5 * rate * period * 1.05  # within half a setpoint step of the held setpoint
    assert abs(np.mean(rate_ff) - rate) < 0.01 * rate  # its rate output is the ramp's
    np.testing.assert_allclose(acc_ff, acc_plain, atol=1e-6)  # on a ramp, once settled, the same acceleration (the staircase's ripple): only the lag differs


def test_parameters_refused_with_their_name():
    with pytest.raises(ParameterError, match="ta_smrc.c1"):
        TaSmrc({"c1": [-1.0, 4.0, 5.0]})
    with pytest.raises(ParameterError, match="ga_stsmc.gamma1"):
        GaStsmc({"gamma1": float("nan")})
    with pytest.raises(ParameterError, match="ta_smrc.bogus"):
        TaSmrc({"bogus": 1.0})
    with pytest.raises(ParameterError, match="position_node.position_rate"):
        LoopConfig.from_trees({"position_rate": 0.0}, {})
    with pytest.raises(ParameterError, match="attitude_rate"):
        LoopConfig.from_trees({"attitude_rate": 240.0}, {})
    with pytest.raises(ParameterError, match="controller"):
        LoopConfig.from_trees({"controller": "lqr"}, {})


def test_box_lsq_meets_the_optimality_conditions_and_matches_scipy():
    """The mixer's bounded least squares: KKT to 1e-12 on random problems; where scipy's BVLS converged, the same x."""
    from scipy.optimize import lsq_linear

    from hexrotor_control.laws.mixer import box_lsq

    rng = np.random.default_rng(0)

    def kkt(a, b, x, lo, hi):
        g = a.T @ (a @ x - b)
        pg = np.where(x <= lo + 1e-12, np.minimum(g, 0), np.where(x >= hi - 1e-12, np.maximum(g, 0), g))
        return np.abs(pg).max() / max(1.0, np.abs(a.T @ b).max())

    compared = 0
    for _ in range(500):
        k = int(rng.integers(3, 7))
        a = np.vstack([rng.normal(size=(4, k)) * rng.uniform(0.1, 100), 0.1 * np.eye(k)])
        b = rng.normal(size=4 + k) * rng.uniform(0.1, 100)
        lo, hi = 0.0, float(rng.uniform(0.1, 2))
        x = box_lsq(a, b, lo, hi)
        assert x.min() >= lo and x.max() <= hi
        assert kkt(a, b, x, lo, hi) < 1e-12
        ref = lsq_linear(a, b, bounds=(lo, hi), method="bvls", tol=1e-14).x
        if kkt(a, b, ref, lo, hi) < 1e-12:
            np.testing.assert_allclose(x, ref, atol=1e-9 * max(1.0, np.abs(ref).max()))
            compared += 1
    assert compared > 400
