name: train_00013
description: sample 13 of campaign train (seed 1701), base train/figure8
duration: 8.0
constants:
  A: 1.5
  w: 0.6
  kv: 0.07490342764260442
  fv: 0.7129879304778223
  kw: 0.09362615704213008
  fw: 1.4689933086027445
  ts: 3.2482389456805594
  dx: -0.05862509965047913
  dy: -0.29109078212146156
  dz: -0.2631341080214839
  sx: 0.6897918103993905
  sy: 0.3873897080569333
  sz: 0.7337937000213992
reference:
  kind: position
  position:
  - A*sin(w*t)
  - A*sin(2*w*t)/2
  - 0
  yaw: 0.6*sin(w*t)
metrics:
  transient: 2.0
disturbance:
  acceleration:
  - dx + sx*0.5*(1 + tanh((t - ts)/0.05)) + kv*0.5*sin(fv*0.5*t)
  - dy + sy*0.5*(1 + tanh((t - ts)/0.05)) + kv*0.5*cos(fv*0.3*t + pi/4)
  - dz + sz*0.5*(1 + tanh((t - ts)/0.05)) + kv*0.2
  angular_acceleration:
  - kw*(0.2 + 0.2*sin(fw*t))
  - kw*(0.15 + 0.1*sin(fw*t))
  - kw*0.1*sin(fw*t)
initial_state:
  position:
  - -0.12111046237010299
  - 0.05011894696752962
  - 0.12298144137607876
  velocity:
  - 0.09415676599770981
  - -0.39855775249287484
  - 0.06987877020055443
  attitude:
  - -0.03444116291133109
  - 0.041023943946428824
  - -0.011346357032613422
vehicle:
  mass_scale: 1.1338359569451866
  inertia_scale:
  - 0.816998115154627
  - 0.9533219174833942
  - 0.7555312848510937
  thrust_coefficient_scale: 0.9779993534055446
  moment_coefficient_scale: 1.0493076404347272
  motor_time_constant: 0.014553388259570909
odometry_noise:
  position: 0.00165760834238185
  velocity: 0.015101730400497115
  attitude: 0.0032943305235242338
  angular_velocity: 0.0047228205601727545
  seed: 1081553125
faults: []
