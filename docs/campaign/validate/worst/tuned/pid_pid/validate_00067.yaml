name: validate_00067
description: sample 67 of campaign validate (seed 4242), base validate/figure8_vertical
duration: 10.0
constants:
  A: 2.0
  w: 0.4
  kv: 0.027414688860430303
  fv: 1.2920130520369981
  kw: 0.7677756036101867
  fw: 1.3903070102863542
  ts: 4.442954091150141
  dx: 0.5063678006551476
  dy: 0.38468777615882643
  dz: 0.10536579746712915
  sx: 0.24441553561240514
  sy: -0.6942057185891658
  sz: -0.5020091406530838
reference:
  kind: position
  position:
  - A*sin(w*t)
  - 0
  - A*sin(2*w*t)/4
  yaw: 0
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
  - -0.14556572982954663
  - -0.08603380539962396
  - 0.003967968797236637
  velocity:
  - 0.03950131341502605
  - -0.20201069637093624
  - 0.08174825343279107
  attitude:
  - -0.01775651702206132
  - -0.015181580309254443
  - -0.03502981491648387
vehicle:
  mass_scale: 1.1853069824120201
  inertia_scale:
  - 1.0388205113316746
  - 1.0799944121073763
  - 0.848656070091111
  thrust_coefficient_scale: 1.0354544374710422
  moment_coefficient_scale: 0.9896965106232158
odometry_noise:
  position: 0.003870575397378422
  velocity: 0.008746525234507963
  attitude: 0.002648895879450558
  angular_velocity: 0.00616516259246045
  seed: 1816760000
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
