"""The compiled kernels: a batch equals its vehicles run one by one, and numba equals plain Python."""

import numpy as np
import pytest

from hexrotor_control.laws.command_filter import CommandFilter
from hexrotor_control.laws.ga_stsmc import GaStsmc, _ga_stsmc_step
from hexrotor_control.laws.ta_smrc import TaSmrc
from hexrotor_control.laws.types import PositionReference
from hexrotor_sim.plant.airframe import Airframe
from hexrotor_sim.plant.dynamics import rk4_advance

RNG = np.random.default_rng(7)


def _batch_plant(n: int):
    masses, inertias, arms = RNG.uniform(1.5, 2.5, n), RNG.uniform(0.03, 0.04, n), RNG.uniform(0.2, 0.3, n)
    afs = [Airframe(mass=m, inertia=(ix, ix * 1.1, 0.06), arm_length=a) for m, ix, a in zip(masses, inertias, arms)]
    state = np.zeros((n, 13))
    state[:, 3:6] = RNG.normal(size=(n, 3))
    q = RNG.normal(size=(n, 4))
    state[:, 6:10] = q / np.linalg.norm(q, axis=1, keepdims=True)
    state[:, 10:13] = RNG.normal(size=(n, 3))
    rotor = RNG.uniform(100, 200, (n, 6))
    cmd = RNG.uniform(100, 200, (n, 6))
    eff = np.ones((n, 6))
    eff[1, 0] = 0.0
    alloc = np.stack([af.allocation_matrix for af in afs])
    lags, dv_scales = [0.0, 0.02, 0.05, 0.0][:n], [1.0, 0.5, 1.0, 2.0][:n]
    phys = np.array([[af.mass, af.gravity, *af.inertia, d, tau, s] for af, d, tau, s in zip(afs, RNG.uniform(0, 0.2, n), lags, dv_scales)])
    dist = RNG.normal(size=(n, 9, 9))
    return state, rotor, cmd, eff, alloc, phys, dist


def test_plant_batch_equals_each_vehicle_alone_and_python():
    state, rotor, cmd, eff, alloc, phys, dist = _batch_plant(4)
    s_b, r_b = state.copy(), rotor.copy()
    rk4_advance(s_b, r_b, cmd, eff, alloc, phys, dist, 1e-3, 4)
    for b in range(4):
        s1, r1 = state[b : b + 1].copy(), rotor[b : b + 1].copy()
        rk4_advance(s1, r1, cmd[b : b + 1], eff[b : b + 1], alloc[b : b + 1], phys[b : b + 1], dist[b : b + 1], 1e-3, 4)
        np.testing.assert_array_equal(s1[0], s_b[b])
        np.testing.assert_array_equal(r1[0], r_b[b])
    s_py, r_py = state.copy(), rotor.copy()
    rk4_advance.py_func(s_py, r_py, cmd, eff, alloc, phys, dist, 1e-3, 4)
    np.testing.assert_allclose(s_py, s_b, rtol=0, atol=1e-13)
    np.testing.assert_allclose(r_py, r_b, rtol=0, atol=1e-10)
    assert not np.array_equal(s_b, state)  # it moved


@pytest.mark.parametrize(
    "params",
    [
        {"integral_form": "paper"},
        {"integral_form": "standard"},
        {"integral_form": "standard", "adaptation": "shtessel2012", "noise_gain": 3.0, "k1_min": 1.0},
        {"kinematics": "body_rates", "adaptive_gains": "scalar", "noise_gain": 2.0},
    ],
)
def test_attitude_law_batch_equals_single_laws(params):
    n, steps = 5, 200
    single = [GaStsmc(params) for _ in range(n)]
    batch = GaStsmc(params, batch=n)
    for _ in range(steps):
        x = RNG.normal(scale=0.3, size=(5, n, 3))
        frozen = RNG.random(n) < 0.2
        tau_b = batch.update(0.004, *x)
        for b, law in enumerate(single):
            np.testing.assert_array_equal(law.update(0.004, *x[:, b]), tau_b[b])
            law.freeze_adaptation(bool(frozen[b]))
        batch.freeze_adaptation(frozen)
    for b, law in enumerate(single):
        np.testing.assert_array_equal(law.k1, batch.k1[b])
        np.testing.assert_array_equal(law.k2, batch.k2[b])
        np.testing.assert_array_equal(law.integral, batch.integral[b])
        np.testing.assert_array_equal(law.dead_band, batch.dead_band[b])
    assert (batch.k1 != 2.0).any()  # the gains adapted


def test_position_law_and_filter_batch_equal_single():
    n = 4
    batch = [TaSmrc({"reaching_eps": 0.5 * (b % 2)}, batch=n) for b in range(2)]
    singles = [[TaSmrc({"reaching_eps": 0.5 * (b % 2)}) for _ in range(n)] for b in range(2)]
    filt_b, filt_s = CommandFilter(0.004, None), [CommandFilter(0.004, None) for _ in range(n)]
    filt_b.reset(np.zeros((n, 3)))
    for f in filt_s:
        f.reset(np.zeros(3))
    for _ in range(100):
        p, v, rp, rv, ra = RNG.normal(scale=0.05, size=(5, n, 3))
        frozen = RNG.random(n) < 0.3
        for law_b, laws in zip(batch, singles):
            u_b = law_b.update(0.02, p, v, PositionReference(rp, rv, ra))
            law_b.freeze_adaptation(frozen)
            for b, law in enumerate(laws):
                np.testing.assert_array_equal(law.update(0.02, p[b], v[b], PositionReference(rp[b], rv[b], ra[b])), u_b[b])
                law.freeze_adaptation(bool(frozen[b]))
        r = RNG.uniform(-3.2, 3.2, (n, 3))
        out_b = filt_b.update(r)
        for b, f in enumerate(filt_s):
            for got, want in zip(f.update(r[b]), out_b):
                np.testing.assert_array_equal(got, want[b])
    assert np.abs(batch[0].disturbance_estimate).max() > 0  # the estimate adapted


def test_attitude_kernel_python_equals_numba():
    n = 3
    x = RNG.normal(scale=0.3, size=(5, n, 3))
    args = (np.array([5.0, 5.0, 7.0]), np.array([0.035, 0.035, 0.06]))
    noise = np.full((n, 6), np.nan)
    noise[:, 3:] = 0.0
    paper = (4.0, 6.0, 0.01, 1e3, 1e6, 1.05, 0.0, 0.0, 4.0, 1.25, 2.0, 0.5, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0)
    printed = (*paper[:15], 1.0, 1.0, 0.0)  # k1_switch 'e'
    shtessel = (4.0, 6.0, 0.01, 1e3, 1e6, 1.05, 1.0, 1.0, 4.0, 1.25, 2.0, 0.5, 3.0, 1.0, 10.0, 0.0, 1.0, 0.0)
    body_rates, scalar = (*paper[:16], 0.0, 0.0), (*shtessel[:16], 1.0, 1.0)
    for gains in (paper, printed, shtessel, body_rates, scalar):
        st = [np.full((n, 3), 2.0), np.full((n, 3), 5.0), np.zeros((n, 3)), noise.copy()]
        st_py = [a.copy() for a in st]
        fr = np.zeros(n, dtype=bool)
        for _ in range(20):
            a = _ga_stsmc_step(0.004, *x, *args, *st, fr, gains)
            b = _ga_stsmc_step.py_func(0.004, *x, *args, *st_py, fr, gains)
            for u, w in zip(a, b):
                np.testing.assert_allclose(u, w, rtol=1e-13, atol=1e-15)
        for u, w in zip(st, st_py):
            np.testing.assert_allclose(u, w, rtol=1e-13, atol=1e-15)
