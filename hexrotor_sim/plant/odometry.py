"""The odometry's noise: one compiled helper for the single vehicle, the batch and the compiled closed loop.

A vehicle's odometry sample is its true state plus, per tick, the scenario's noise: position,
velocity and body rates plus ``std`` times a standard normal each, the attitude a small
rotation (Euler angles plus ``std`` times normals, back to a quaternion). The twelve normals of
a tick are drawn from the vehicle's generator in that order: position (3), velocity (3),
attitude (3), rates (3).
"""

from __future__ import annotations

from hexrotor_sim._jit import cache_depends_on, njit
from hexrotor_sim.plant import rotation
from hexrotor_sim.plant.rotation import euler_to_quat, quat_to_euler


@njit
def add_noise(s, std, z, j):  # noqa: ANN001, ANN201
    """Each noisy row of ``s`` (B, 13) plus its noise: ``std`` (B, 4: position, velocity, attitude, rates), normals ``z[b, j]`` (B, ticks, 12).

    A row whose four deviations are all 0 is left as it is (its true state).
    """
    for b in range(s.shape[0]):
        sp, sv, sa, sw = std[b, 0], std[b, 1], std[b, 2], std[b, 3]
        if sp == 0.0 and sv == 0.0 and sa == 0.0 and sw == 0.0:
            continue
        for i in range(3):
            s[b, i] = s[b, i] + sp * z[b, j, i]
            s[b, 3 + i] = s[b, 3 + i] + sv * z[b, j, 3 + i]
            s[b, 10 + i] = s[b, 10 + i] + sw * z[b, j, 9 + i]
        r, p, y = quat_to_euler(s[b, 6], s[b, 7], s[b, 8], s[b, 9])
        s[b, 6], s[b, 7], s[b, 8], s[b, 9] = euler_to_quat(r + sa * z[b, j, 6], p + sa * z[b, j, 7], y + sa * z[b, j, 8])


cache_depends_on((add_noise,), (rotation,))
