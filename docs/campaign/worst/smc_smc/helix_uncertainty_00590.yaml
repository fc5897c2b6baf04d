name: helix_uncertainty_00590
description: sample 590 of campaign helix_uncertainty (seed 2025)
duration: 10.0
constants:
  r: 1.0
  w: 0.5
  h: 0.2
  kv: 1.4931520122793198
  kw: 0.7087161782192266
  fv: 1.3049724618856429
  fw: 1.155961523086056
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
  - 0.39453766464931345
  - 0.4600780005083684
  - 1.3205428773263213
vehicle:
  mass_scale: 0.8759339750089057
  inertia_scale:
  - 1.0413911016613178
  - 1.2793446256930419
  - 0.899284171815856
  thrust_coefficient_scale: 1.092980196394814
  moment_coefficient_scale: 1.0659492273605133
  arm_length_scale: 1.0288689301363758
odometry_noise:
  position: 0.0006334717885156922
  velocity: 0.0012419588581898133
  attitude: 0.00017744670729842626
  angular_velocity: 0.004932344869316504
  seed: 1956066732
faults: []
initial_state:
  position:
  - 0.006870100917470302
  - -0.02768785001112597
  - -0.06272401729665204
  attitude:
  - 0.014548981560931885
  - -0.006742748258339327
  - -0.0360085321976425
