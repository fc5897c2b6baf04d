"""Scalar rotation helpers for the hot path (quaternions are ``[x, y, z, w]``, as in ROS).

These are plain-float functions on purpose (compiled with numba, so the batch kernels below
call the same code): the runner calls them thousands of times per simulated second, where a
``scipy.spatial.transform.Rotation`` object costs tens of microseconds per construction.
Tests check them against scipy.

Euler angles are roll-pitch-yaw (phi, theta, psi) with R = Rz(psi) Ry(theta) Rx(phi)
(intrinsic ZYX), which is the convention of the paper's eq. 5 and of ``tf2``.
"""

from __future__ import annotations

import math

import numpy as np

from hexrotor_sim._jit import njit


@njit
def quat_to_euler(x: float, y: float, z: float, w: float) -> tuple[float, float, float]:
    """Roll, pitch, yaw (rad) of a unit quaternion; pitch is clamped at +-90 deg."""
    roll = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    sp = 2.0 * (w * y - z * x)
    pitch = math.asin(1.0 if sp > 1.0 else (-1.0 if sp < -1.0 else sp))
    yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    return roll, pitch, yaw


@njit
def euler_to_quat(roll: float, pitch: float, yaw: float) -> tuple[float, float, float, float]:
    """Unit quaternion ``(x, y, z, w)`` of ZYX Euler angles (rad)."""
    cr, sr = math.cos(0.5 * roll), math.sin(0.5 * roll)
    cp, sp = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    cy, sy = math.cos(0.5 * yaw), math.sin(0.5 * yaw)
    return (
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    )


def rotate(q: tuple[float, float, float, float], v: tuple[float, float, float]) -> tuple[float, float, float]:
    """Rotate body vector ``v`` into the world frame by unit quaternion ``q``."""
    x, y, z, w = q
    vx, vy, vz = v
    # t = 2 q_vec x v ; v' = v + w t + q_vec x t
    tx = 2.0 * (y * vz - z * vy)
    ty = 2.0 * (z * vx - x * vz)
    tz = 2.0 * (x * vy - y * vx)
    return (
        vx + w * tx + (y * tz - z * ty),
        vy + w * ty + (z * tx - x * tz),
        vz + w * tz + (x * ty - y * tx),
    )


def wrap_angle(a: float) -> float:
    """Wrap an angle to [-pi, pi)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


@njit
def quat_to_euler_batch(q: np.ndarray) -> np.ndarray:
    """:func:`quat_to_euler` of every row of ``q`` (B, 4) -> (B, 3)."""
    out = np.empty((q.shape[0], 3))
    for b in range(q.shape[0]):
        out[b, 0], out[b, 1], out[b, 2] = quat_to_euler(q[b, 0], q[b, 1], q[b, 2], q[b, 3])
    return out


@njit
def euler_to_quat_batch(e: np.ndarray) -> np.ndarray:
    """:func:`euler_to_quat` of every row of ``e`` (B, 3) -> (B, 4)."""
    out = np.empty((e.shape[0], 4))
    for b in range(e.shape[0]):
        out[b, 0], out[b, 1], out[b, 2], out[b, 3] = euler_to_quat(e[b, 0], e[b, 1], e[b, 2])
    return out
