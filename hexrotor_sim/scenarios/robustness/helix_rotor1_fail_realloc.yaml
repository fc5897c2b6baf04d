# Robustness case beyond the paper: Helix, rotor 1 fails (0 % thrust) at t = 5 s; the mixer is told at once and re-allocates over the other five.
# Everything else as in helix.yaml (reference, disturbances).
name: helix_rotor1_fail_realloc
description: Helix, rotor 1 fails (0 % thrust) at t = 5 s; the mixer is told at once and re-allocates over the other five.
duration: 12.0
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
  transient: 7.0
faults:
- rotor: 1
  time: 5.0
  efficiency: 0.0
allocation:
  reallocate: true
  detection_delay: 0.0
