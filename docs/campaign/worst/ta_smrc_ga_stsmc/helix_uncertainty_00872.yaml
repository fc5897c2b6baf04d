name: helix_uncertainty_00872
description: sample 872 of campaign helix_uncertainty (seed 2025)
duration: 10.0
constants:
  r: 1.0
  w: 0.5
  h: 0.2
  kv: 1.9935136325708058
  kw: 1.2024521899913305
  fv: 1.2435511923582012
  fw: 1.4762115191424212
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - h*t
  yaw: 0
disturbance:
  acceleration:
  - kv*0.5*sin(fv*0.5*t)
  - kv*0.5*cos(fv*0.3*t + pi/4)
  - kv*0.2
  angular_acceleration:
  - kw*(0.2 + 0.2*sin(fw*t))
  - kw*(0.15 + 0.1*sin(fw*t))
  - kw*0.1*sin(fw*t)
metrics:
  transient: 2.0
wind:
  drag_coefficient: 0.2
  velocity:
  - -0.14316731348310388
  - -0.22560433199144553
  - -0.9609020417972335
vehicle:
  mass_scale: 0.8489248556974278
  inertia_scale:
  - 1.083065577721879
  - 1.274780685328906
  - 0.9140492149116168
  thrust_coefficient_scale: 1.0413728565918656
  moment_coefficient_scale: 1.0614037799168539
  arm_length_scale: 0.9583845326959842
odometry_noise:
  position: 0.002910018275292479
  velocity: 0.0017517280061777852
  attitude: 0.00028890176745982734
  angular_velocity: 0.005994669575814541
  seed: 1613688163
faults: []
initial_state:
  position:
  - -0.02047740160045033
  - 0.07567189256190925
  - 0.0724176610309026
  attitude:
  - -3.6399586469977496e-05
  - -0.01732342484456464
  - -0.015898302952985444
