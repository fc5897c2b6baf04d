import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from hexrotor_sim.plant.airframe import Airframe
from hexrotor_sim.plant.disturbances import SampledDisturbance
from hexrotor_sim.plant.dynamics import Plant, RotorFault
from hexrotor_sim.plant.rotation import euler_to_quat, quat_to_euler, rotate, wrap_angle
from hexrotor_sim.scenarios.expressions import vector

AF = Airframe()


def test_hover_holds_position_over_10s():
    plant = Plant(AF, dt=1e-3)
    plant.reset()
    plant.set_command([AF.hover_speed] * 6)
    for _ in range(10_000):
        plant.step()
    assert np.abs(plant.position).max() < 1e-6
    assert abs(plant.t - 10.0) < 1e-12
    assert AF.hover_speed == pytest.approx(138.83, abs=0.01)


def test_torque_free_spin_conserves_angular_momentum_and_unit_quaternion():
    # all rotors stopped: no thrust, no torque; an asymmetric spin tumbles but H is constant
    af = Airframe(inertia=(0.035, 0.045, 0.06))
    plant = Plant(af, dt=1e-3)
    plant.reset(angular_velocity=(1.0, -2.0, 3.0), rotor_speed=[0.0] * 6)
    h0 = plant.angular_momentum_world()
    worst_q = 0.0
    for _ in range(10_000):
        plant.step()
        worst_q = max(worst_q, abs(np.linalg.norm(plant.quaternion) - 1.0))
    drift = np.linalg.norm(plant.angular_momentum_world() - h0) / np.linalg.norm(h0)
    assert drift < 1e-6
    assert worst_q < 1e-12


def test_allocation_matches_paper_eq37_structure():
    m = AF.allocation_matrix
    ct, cm, arm = AF.thrust_coefficient, AF.moment_coefficient, AF.arm_length
    s30, c30 = math.sin(math.pi / 6), math.cos(math.pi / 6)
    np.testing.assert_allclose(m[0], [ct] * 6)
    np.testing.assert_allclose(np.abs(m[1]), [arm * ct * s30, arm * ct * s30, arm * ct, arm * ct * s30, arm * ct * s30, arm * ct], rtol=1e-12)
    np.testing.assert_allclose(np.abs(m[2]), [arm * ct * c30, arm * ct * c30, 0, arm * ct * c30, arm * ct * c30, 0], atol=1e-18)
    np.testing.assert_allclose(np.abs(m[3]), [cm] * 6)
    # paper Table 1 roll signs (+ - - - + +), spin alternating, front lifts nose (negative pitch in FLU)
    assert list(np.sign(m[1])) == [1, -1, -1, -1, 1, 1]
    assert list(np.sign(m[3])) == [-1, 1, -1, 1, -1, 1]
    assert m[2, 0] < 0 and m[2, 1] < 0 and m[2, 3] > 0 and m[2, 4] > 0
    np.testing.assert_allclose(m @ np.linalg.pinv(m), np.eye(4), atol=1e-9)
    assert np.linalg.matrix_rank(m) == 4


def test_allocation_from_geometry_cross_product():
    r = AF.rotor_positions
    w2 = np.array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]) * 1e4
    f = AF.thrust_coefficient * w2
    tau = sum(np.cross(r[i], [0, 0, f[i]]) for i in range(6))
    wrench = AF.allocation_matrix @ w2
    np.testing.assert_allclose(wrench[1:3], tau[:2], rtol=1e-12)


def test_rotation_helpers_agree_with_scipy():
    rng = np.random.default_rng(1)
    for _ in range(50):
        rpy = rng.uniform([-3, -1.5, -3], [3, 1.5, 3])
        q = euler_to_quat(*rpy)
        ref = Rotation.from_euler("ZYX", rpy[::-1])
        np.testing.assert_allclose(np.abs(np.dot(q, ref.as_quat())), 1.0, atol=1e-12)
        np.testing.assert_allclose(quat_to_euler(*q), rpy, atol=1e-9)
        v = rng.normal(size=3)
        np.testing.assert_allclose(rotate(q, tuple(v)), ref.apply(v), atol=1e-12)
    assert wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2)
    assert wrap_angle(-3 * math.pi / 2) == pytest.approx(math.pi / 2)


def test_sampled_disturbance_equals_direct_evaluation():
    acc = vector(["sin(t)", "2*cos(3*t)", "ln(1+t)"], {}, "a")
    ang = vector(["t", "0", "exp(-t)"], {}, "w")
    d = SampledDisturbance(acc, ang, dt=1e-3, block=100)
    for t in (0.0, 0.0005, 0.0731, 1.2345, 7.0):
        dv, dw = d(t)
        np.testing.assert_allclose(dv, acc(t), rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(dw, ang(t), rtol=1e-12, atol=1e-15)


def test_failed_rotor_and_motor_lag():
    plant = Plant(AF, dt=1e-3, motor_time_constant=0.025, faults=[RotorFault(1, 0.5, 0.0)])
    plant.reset()
    plant.set_command([0.0] * 6)
    for _ in range(25):
        plant.step()
    # first-order lag: after one time constant the speed is at e^-1 of the start
    assert plant.rotor_speed[0] == pytest.approx(AF.hover_speed * math.exp(-1.0), rel=1e-9)
    for _ in range(500):
        plant.step()
    assert plant.efficiency[0] == 0.0 and plant.efficiency[1] == 1.0


def test_bad_commands_are_refused():
    plant = Plant(AF)
    with pytest.raises(ValueError, match="non-finite"):
        plant.set_command([float("nan")] * 6)
    with pytest.raises(ValueError):
        Plant(AF, dt=0.01)
    plant.set_command([1e6] * 6)
    assert max(plant.command) == AF.rotor_speed_max


def test_wind_drag_pushes_toward_wind_velocity():
    zero = vector([0, 0, 0], {}, "z")
    wind = vector(["3.0", "0", "0"], {}, "w")
    plant = Plant(AF, dt=1e-3, disturbance=SampledDisturbance(zero, zero, wind, dt=1e-3), drag_coefficient=0.5)
    plant.reset()
    plant.set_command([AF.hover_speed] * 6)
    for _ in range(2000):
        plant.step()
    # first-order approach to the wind speed with rate c/m
    expected = 3.0 * (1 - math.exp(-0.5 / AF.mass * 2.0))
    assert plant.velocity[0] == pytest.approx(expected, rel=1e-6)
