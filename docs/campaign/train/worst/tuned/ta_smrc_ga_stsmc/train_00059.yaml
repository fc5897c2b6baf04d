name: train_00059
description: sample 59 of campaign train (seed 1701), base train/hover_yaw
duration: 8.0
constants:
  W: 0.5
  kv: 0.9917542394928852
  fv: 1.400203708747757
  kw: 0.3665581626187062
  fw: 1.0338694335003664
  ts: 4.606578443291962
  dx: 0.5480682526039359
  dy: -0.017308263884964203
  dz: 0.17171096234865801
  sx: 0.43798072354792317
  sy: -0.6124195524379532
  sz: -0.3447050999988111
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
  - -0.003519785312063463
  - 0.06408305398391693
  - 0.0646856487392901
  velocity:
  - -0.2997215511830392
  - 0.22652140481671093
  - -0.13439063944122345
  attitude:
  - -0.012263345080750453
  - -0.05598398668150962
  - 0.0006775011615598967
vehicle:
  mass_scale: 1.0823597358725576
  inertia_scale:
  - 1.26032834802756
  - 1.1805212867444481
  - 0.9312735746982501
  thrust_coefficient_scale: 0.9564143868697961
  moment_coefficient_scale: 1.0336458435801297
  motor_time_constant: 0.021543251846395356
odometry_noise:
  position: 0.007969121476745646
  velocity: 0.01909978296267108
  attitude: 0.0008669651034075315
  angular_velocity: 0.00922726024945688
  seed: 1001423984
faults:
- rotor: 4
  time: 5.0
  efficiency: 0.7
