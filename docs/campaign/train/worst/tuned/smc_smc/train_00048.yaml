name: train_00048
description: sample 48 of campaign train (seed 1701), base train/hover_yaw
duration: 8.0
constants:
  W: 0.5
  kv: 1.1255699343120726
  fv: 1.3596612591682673
  kw: 0.04540921027704736
  fw: 1.3130137755989693
  ts: 4.329240516324447
  dx: -0.5717296630343277
  dy: 0.38741187258659004
  dz: -0.38816008154123405
  sx: 0.0751992938339443
  sy: 0.601853095594584
  sz: -0.7954619273773731
reference:
  kind: position
  position:
  - 0.5*0.5*(1 + tanh((t - 4)/W))
  - 0.5*0.5*(1 + tanh((t - 4)/W))
  - 0
  yaw: 0.5*(1 + tanh((t - 2.5)/W)) - 0.5*(1 + tanh((t - 6)/W))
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
  - 0.10349683448049594
  - 0.04396607753539074
  - -0.006032319453569766
  velocity:
  - 0.04738272936998788
  - -0.22946476898293056
  - -0.19516166249398414
  attitude:
  - 0.03381877201208724
  - -0.00790324879381551
  - 0.0011293302683027435
vehicle:
  mass_scale: 1.1719883669821762
  inertia_scale:
  - 0.7970377943025796
  - 1.181104408189158
  - 0.9238928450000227
  thrust_coefficient_scale: 0.9819419030078207
  moment_coefficient_scale: 0.994601844290095
  motor_time_constant: 0.01631974639438367
odometry_noise:
  position: 0.0002827841959817201
  velocity: 0.00893978959660118
  attitude: 0.0007862212220021966
  angular_velocity: 0.003614866697250343
  seed: 1031043692
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
