# Robustness case beyond the paper: Helix in 2 m/s wind from -x with two gusts of 3 m/s (t = 4 s and 7 s), linear drag 0.3 N s/m.
# Everything else as in helix.yaml (reference, disturbances).
name: helix_wind_gusts
description: Helix in 2 m/s wind from -x with two gusts of 3 m/s (t = 4 s and 7 s), linear drag 0.3 N s/m.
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
wind:
  velocity:
  - 2 + 3*exp(-(t - 4)**2/0.3) + 3*exp(-(t - 7)**2/0.3)
  - 0.5*sin(0.8*t)
  - '0'
  drag_coefficient: 0.3
