name: validate_00257
description: sample 257 of campaign validate (seed 4242), base validate/circle_yaw
duration: 10.0
constants:
  r: 1.2
  w: 0.8
  kv: 0.4510869502099506
  fv: 0.5889303626027124
  kw: 1.0680426995808652
  fw: 1.0007604152381493
  ts: 5.361245878488851
  dx: -0.2693973118624198
  dy: 0.5890138736585996
  dz: -0.28639872496686203
  sx: -0.4819399720661478
  sy: -0.08710749610236124
  sz: 0.5787727872130712
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - 0
  yaw: 0.7*sin(0.6*t)
metrics:
  transient: 2.0
disturbance:
  acceleration:
  - dx + sx*0.5*(1 + tanh((t - ts)/0.05)) + kv*0.5*sin(fv*0.5*t)
  - dy + sy*0.5*(1 + tanh((t - ts)/0.05)) + kv*0.5*cos(fv*0.3*t + pi/4)
  - dz + sz*0.5*(1 + tanh((t - ts)/0.05)) + kv*0.2
  angular_acceleration:
  - kw*ln(1 + t)
  - kw*ln(1 + t)
  - kw*ln(1 + 2*t)
initial_state:
  position:
  - 0.011563573726485123
  - 0.12804863063017166
  - -0.2293678175377175
  velocity:
  - 0.06895488832409401
  - 0.11168935126807758
  - -0.01112041854835887
  attitude:
  - 0.023953576342216128
  - -0.03104467391072077
  - 0.0044158581368346625
vehicle:
  mass_scale: 1.0572821627392155
  inertia_scale:
  - 1.140294759600391
  - 1.1954674920240889
  - 0.9838170321439295
  thrust_coefficient_scale: 1.00539965979641
  moment_coefficient_scale: 0.9763298153727097
odometry_noise:
  position: 0.00043250839327947156
  velocity: 0.00230128989364105
  attitude: 0.00032844750645511433
  angular_velocity: 0.00672754001429932
  seed: 753107498
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
