name: helix_uncertainty_00230
description: sample 230 of campaign helix_uncertainty (seed 2025)
duration: 10.0
constants:
  r: 1.0
  w: 0.5
  h: 0.2
  kv: 0.3745593468650379
  kw: 1.232925543542935
  fv: 0.9896785846401853
  fw: 1.18116371193917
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
  - 0.01602461391212937
  - -0.7541418253305184
  - 0.8800128757959552
vehicle:
  mass_scale: 1.1908095611032414
  inertia_scale:
  - 0.7704775028223829
  - 0.9042173940381322
  - 0.9094948826673899
  thrust_coefficient_scale: 0.9217478947254361
  moment_coefficient_scale: 0.9711630787182732
  arm_length_scale: 1.0020596436070208
odometry_noise:
  position: 0.0006932118812357485
  velocity: 0.00824383926226879
  attitude: 0.00027363322203463315
  angular_velocity: 0.009773820142064389
  seed: 688711430
faults:
- rotor: 1
  time: 5.0
  efficiency: 0.5
initial_state:
  position:
  - 0.0013375433412352918
  - -0.00249815080380704
  - -0.021361343384648776
  attitude:
  - 0.006921804965350379
  - -0.037964594891258766
  - -0.0009165870461708648
