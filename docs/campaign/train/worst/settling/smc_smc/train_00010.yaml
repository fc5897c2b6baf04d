name: train_00010
description: sample 10 of campaign train (seed 1701), base train/figure8
duration: 8.0
constants:
  A: 1.5
  w: 0.6
  kv: 0.466019031955499
  fv: 1.1812969232525286
  kw: 0.5871406619525606
  fw: 1.2366986350833957
  ts: 4.495214953934447
  dx: -0.1485351918936102
  dy: 0.3003199904620545
  dz: -0.36067439069171464
  sx: 0.7339107466764629
  sy: -0.2939998684270586
  sz: 0.5395532767368423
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
  - 0.029907388838500748
  - 0.05057159674158887
  - -0.1310997517334639
  velocity:
  - -0.26226463611684625
  - 0.02861784466681159
  - 0.11636580467134788
  attitude:
  - 0.006485851525592247
  - 0.053024921632773336
  - -0.04545249163017928
vehicle:
  mass_scale: 0.8374744940178611
  inertia_scale:
  - 1.1271220697090167
  - 1.0837121374366354
  - 0.7667520948838116
  thrust_coefficient_scale: 0.9708998136316097
  moment_coefficient_scale: 0.9712053239197438
odometry_noise:
  position: 0.0075232488691535085
  velocity: 0.017776838698949308
  attitude: 0.0004388536064065589
  angular_velocity: 0.007804950260426946
  seed: 135679803
faults:
- rotor: 4
  time: 5.0
  efficiency: 0.7
