"""The attitude laws with R(eta) of eq. 6 in them (eqs. 30-35) against an independent evaluation, and their readings."""

import math

import numpy as np
import pytest

from hexrotor_control.laws.baselines import PidAttitude, SmcAttitude
from hexrotor_control.laws.ga_stsmc import GaStsmc

RNG = np.random.default_rng(30)
INERTIA = np.array([0.035, 0.035, 0.06])


def euler_matrix(eta: np.ndarray) -> np.ndarray:
    """R(eta) of eq. 6: d(eta)/dt = R omega (roll, pitch, yaw; ZYX)."""
    phi, theta = eta[0], eta[1]
    sp, cp, tt, ct = math.sin(phi), math.cos(phi), math.tan(theta), math.cos(theta)
    return np.array([[1.0, sp * tt, cp * tt], [0.0, cp, -sp], [0.0, sp / ct, cp / ct]])


def euler_matrix_rate(eta: np.ndarray, eta_dot: np.ndarray, h: float = 1e-6) -> np.ndarray:
    """d R(eta(t))/dt by a central difference along eta_dot (independent of the law's closed form)."""
    return (euler_matrix(eta + h * eta_dot) - euler_matrix(eta - h * eta_dot)) / (2.0 * h)


def eq35(eta, omega, eta_d, eta_d_dot, eta_d_ddot, c3, k1, z):  # noqa: ANN001, ANN201
    """Eq. 35 as printed: tau = g^-1 (-c3 de - f - k1 |s|^(1/2) sgn(s) - z), f and g of eq. 31."""
    r = euler_matrix(eta)
    rate = r @ omega
    e = (eta - eta_d + np.pi) % (2 * np.pi) - np.pi
    de = rate - eta_d_dot
    s = c3 * e + de
    i_inv = np.diag(1.0 / INERTIA)
    f = euler_matrix_rate(eta, rate) @ omega - r @ i_inv @ np.cross(omega, INERTIA * omega) - eta_d_ddot
    g = r @ i_inv
    return np.linalg.solve(g, -c3 * de - f - k1 * np.sqrt(np.abs(s)) * np.sign(s) - z), s


def _random_state(large: bool) -> tuple[np.ndarray, ...]:
    lim = 1.45 if large else 0.3  # up to 83 deg of roll and pitch
    eta = np.array([RNG.uniform(-lim, lim), RNG.uniform(-lim, lim), RNG.uniform(-np.pi, np.pi)])
    omega, eta_d_dot, eta_d_ddot = RNG.normal(scale=2.0, size=3), RNG.normal(scale=1.0, size=3), RNG.normal(scale=5.0, size=3)
    eta_d = eta + RNG.normal(scale=0.4, size=3)
    return eta, omega, eta_d, eta_d_dot, eta_d_ddot


@pytest.mark.parametrize("large", [False, True], ids=["small", "large_roll_pitch"])
def test_ga_stsmc_with_r_equals_an_independent_eq35(large):
    c3 = np.array([5.0, 6.0, 7.0])
    for _ in range(50):
        law = GaStsmc({"c3": c3.tolist(), "integral_form": "standard"}, inertia=INERTIA)
        law.k1[:] = RNG.uniform(1.0, 5.0, 3)
        law.integral[:] = RNG.normal(size=3)  # the standard form's z is the integral itself
        k1, z = law.k1.copy(), law.integral.copy()
        x = _random_state(large)
        want, s = eq35(*x, c3, k1, z)
        got = law.update(0.004, *x)
        np.testing.assert_allclose(law.sliding_surface, s, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(got, want, rtol=1e-6, atol=1e-9)


def test_smc_and_pid_with_r_equal_their_independent_forms():
    c, ks, big_k, phi = np.array([5.0, 5.0, 7.0]), np.full(3, 5.0), np.full(3, 4.0), 0.05
    kp, kd = np.array([25.0, 25.0, 49.0]), np.array([10.0, 10.0, 14.0])
    for _ in range(50):
        eta, omega, eta_d, eta_d_dot, eta_d_ddot = x = _random_state(True)
        r = euler_matrix(eta)
        rate = r @ omega
        e = (eta - eta_d + np.pi) % (2 * np.pi) - np.pi
        de = rate - eta_d_dot
        s = c * e + de
        acc = -c * de + eta_d_ddot - euler_matrix_rate(eta, rate) @ omega - ks * s - big_k * np.clip(s / phi, -1, 1)
        smc = INERTIA * np.linalg.solve(r, acc) + np.cross(omega, INERTIA * omega)
        np.testing.assert_allclose(SmcAttitude(None, inertia=INERTIA).update(0.004, *x), smc, rtol=1e-6, atol=1e-9)
        pid = -INERTIA * np.linalg.solve(r, kp * e + kd * de)  # the integral starts at zero
        np.testing.assert_allclose(PidAttitude(None, inertia=INERTIA).update(0.004, *x), pid, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("cls", [GaStsmc, SmcAttitude, PidAttitude], ids=lambda c: c.__name__)
def test_at_level_attitude_and_zero_rates_the_law_equals_the_r_identity_law(cls):
    printed, simplified = cls(None, inertia=INERTIA), cls({"kinematics": "body_rates"}, inertia=INERTIA)
    for _ in range(30):
        eta = np.array([0.0, 0.0, RNG.uniform(-np.pi, np.pi)])
        _, _, eta_d, eta_d_dot, eta_d_ddot = _random_state(False)
        a = printed.update(0.004, eta, np.zeros(3), eta_d, eta_d_dot, eta_d_ddot)
        b = simplified.update(0.004, eta, np.zeros(3), eta_d, eta_d_dot, eta_d_ddot)
        np.testing.assert_allclose(a, b, rtol=1e-15, atol=1e-15)
    # away from level they differ: R(eta) is in the law
    x = _random_state(True)
    assert not np.allclose(cls(None, inertia=INERTIA).update(0.004, *x), cls({"kinematics": "body_rates"}, inertia=INERTIA).update(0.004, *x))


@pytest.mark.parametrize("theta", [np.pi / 2, -np.pi / 2, np.pi / 2 - 1e-9, 1.5707])
def test_the_pitch_singularity_gives_a_finite_torque(theta):
    eta, omega = np.array([0.3, theta, 0.1]), np.array([0.5, -0.7, 1.1])
    for law in (GaStsmc(None, inertia=INERTIA), SmcAttitude(None, inertia=INERTIA), PidAttitude(None, inertia=INERTIA)):
        tau = law.update(0.004, eta, omega, np.zeros(3), np.zeros(3), np.zeros(3))
        assert np.isfinite(tau).all() and np.isfinite(law.debug().get("sliding_surface", tau)).all()


def test_scalar_gains_use_the_norm_of_s():
    dt, e = 0.004, np.array([0.3, -0.4, 0.0])  # c3 = 1 and no rates: s = e, ||s|| = 0.5
    common = {"c3": [1.0, 1.0, 1.0], "kinematics": "body_rates"}
    scalar, per_axis = GaStsmc({**common, "adaptive_gains": "scalar"}, inertia=INERTIA), GaStsmc(common, inertia=INERTIA)
    z3 = np.zeros(3)
    tau = scalar.update(dt, e, z3, z3, z3, z3)
    np.testing.assert_allclose(tau, -INERTIA * 2.0 * math.sqrt(0.5) * np.array([1.0, -1.0, 0.0]), rtol=1e-15)
    np.testing.assert_allclose(scalar.k1, np.full(3, 2.0 + 4.0 * dt), rtol=1e-15)  # ||s|| > delta on every axis
    np.testing.assert_allclose(scalar.k2, np.full(3, 5.0 + 6.0 * dt * 0.5), rtol=1e-15)
    np.testing.assert_allclose(scalar.integral, dt * np.array([1.0, -1.0, 0.0]), rtol=1e-15)
    tau = per_axis.update(dt, e, z3, z3, z3, z3)
    np.testing.assert_allclose(tau, -INERTIA * 2.0 * np.sqrt(np.abs(e)) * np.sign(e), rtol=1e-15)
    np.testing.assert_allclose(per_axis.k1, [2.0 + 4.0 * dt, 2.0 + 4.0 * dt, 2.0], rtol=1e-15)
    np.testing.assert_allclose(per_axis.k2, 5.0 + 6.0 * dt * np.abs(e), rtol=1e-15)
    # the switch on e: ||e|| for scalar gains
    on_e = GaStsmc({**common, "adaptive_gains": "scalar", "k1_switch": "e", "delta": 0.45}, inertia=INERTIA)
    on_e.update(dt, e, z3, z3, z3, z3)
    np.testing.assert_allclose(on_e.k1, np.full(3, 2.0 + 4.0 * dt), rtol=1e-15)  # ||e|| = 0.5 > 0.45 > |e_i|
