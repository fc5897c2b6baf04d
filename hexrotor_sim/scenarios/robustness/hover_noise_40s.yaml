# Settling check beyond the paper (docs/scenarios.md): 40 s hover at the origin with white
# odometry noise at the level of helix_noise (1 cm, 2 cm/s, 0.2 deg, 0.01 rad/s), no disturbance.
# An adaptive gain law that only grows (GA-STSMC eq. 36 as read) keeps growing here.
name: hover_noise_40s
description: '40 s hover with white odometry noise: 1 cm, 2 cm/s, 0.2 deg, 0.01 rad/s.'
duration: 40.0
reference:
  kind: position
  position: [0, 0, 0]
  yaw: 0
odometry_noise: {position: 0.01, velocity: 0.02, attitude: 0.0035, angular_velocity: 0.01, seed: 7}
metrics:
  transient: 10.0
