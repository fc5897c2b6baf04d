name: train_00020
description: sample 20 of campaign train (seed 1701), base train/climb_yaw
duration: 8.0
constants:
  vz: 0.6
  wy: 0.4
  kv: 0.7381145130141579
  fv: 1.0839213555004386
  kw: 0.40840035754266646
  fw: 0.8245200280552973
  ts: 4.314834678195534
  dx: -0.26779715624207306
  dy: -0.5162700217987078
  dz: 0.4968730948083503
  sx: -0.04801274149746004
  sy: -0.5201711704334926
  sz: 0.4364045123762139
reference:
  kind: position
  position:
  - 0.5*(1 - cos(0.5*t))
  - 0
  - vz*t
  yaw: wy*t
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
  - -0.025419413814194703
  - 0.12268764330793386
  - -0.13865012515091374
  velocity:
  - -0.21450509309431795
  - 0.36640872947277436
  - 0.05331637783252054
  attitude:
  - -0.017350356595872394
  - -0.023819423429240084
  - -0.01827115523491786
vehicle:
  mass_scale: 0.8944874000193201
  inertia_scale:
  - 0.8902452788440851
  - 1.1424364902277495
  - 0.9858449427467599
  thrust_coefficient_scale: 1.0225831871859024
  moment_coefficient_scale: 0.9641196496570372
odometry_noise:
  position: 0.00045104932046274306
  velocity: 0.0005005202331759095
  attitude: 0.00014888512439946517
  angular_velocity: 0.006901903622676626
  seed: 385309870
faults: []
