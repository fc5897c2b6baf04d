# Robustness case beyond the paper: Helix with white odometry noise: 1 cm, 2 cm/s, 0.2 deg, 0.01 rad/s.
# Everything else as in helix.yaml (reference, disturbances).
name: helix_noise
description: 'Helix with white odometry noise: 1 cm, 2 cm/s, 0.2 deg, 0.01 rad/s.'
duration: 10.0
constants:
  r: 1.0
  w: 0.5
  h: 0.2
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - h*t
  yaw: 0
disturbance:
  acceleration:
  - 0.5*sin(0.5*t)
  - 0.5*cos(0.3*t + pi/4)
  - 0.2
  angular_acceleration:
  - 0.2 + 0.2*sin(t)
  - 0.15 + 0.1*sin(t)
  - 0.1*sin(t)
metrics:
  transient: 2.0
odometry_noise:
  position: 0.01
  velocity: 0.02
  attitude: 0.0035
  angular_velocity: 0.01
  seed: 7
