name: train_00014
description: sample 14 of campaign train (seed 1701), base train/figure8
duration: 8.0
constants:
  A: 1.5
  w: 0.6
  kv: 0.9294184940677565
  fv: 0.5274987530062217
  kw: 1.000346443800419
  fw: 0.8085150206846574
  ts: 4.524387730995164
  dx: -0.4858667350752184
  dy: -0.3277970846229345
  dz: -0.39423825942739116
  sx: -0.6237972744911403
  sy: 0.6356416752792153
  sz: -0.24219558525545892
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
  - 0.0619326119479106
  - -0.021503547780333754
  - 0.11489179329521804
  velocity:
  - 0.19289178327559434
  - 0.2145635236422122
  - 0.12903495269443696
  attitude:
  - -0.007832715388784849
  - -0.011488932363019936
  - 0.013036040843717244
vehicle:
  mass_scale: 1.0895472202771117
  inertia_scale:
  - 1.1020473315215462
  - 0.7365747440081084
  - 1.1847019727138584
  thrust_coefficient_scale: 0.9674337706963249
  moment_coefficient_scale: 0.9539944539549509
odometry_noise:
  position: 0.0016469800147542047
  velocity: 0.003938019484361892
  attitude: 0.00010736449559518263
  angular_velocity: 0.0040872238526811575
  seed: 115643430
faults: []
