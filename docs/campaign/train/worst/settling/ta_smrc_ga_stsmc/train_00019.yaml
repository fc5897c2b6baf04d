name: train_00019
description: sample 19 of campaign train (seed 1701), base train/figure8
duration: 8.0
constants:
  A: 1.5
  w: 0.6
  kv: 0.5262524414463443
  fv: 0.6398954333075767
  kw: 0.5630635023988027
  fw: 0.5304895891992085
  ts: 5.949522461938242
  dx: -0.3607012451259527
  dy: -0.33374774899243853
  dz: -0.42015899912504306
  sx: -0.004030145775375749
  sy: -0.3558450760781803
  sz: 0.24911907492155683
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
  - -0.011551775548101662
  - 0.07155083432312102
  - -0.05079827545760739
  velocity:
  - 0.18929479775614466
  - 0.348686557102736
  - 0.13171394243350323
  attitude:
  - 0.022563706518746122
  - -0.03260618887428271
  - 0.04908021995202508
vehicle:
  mass_scale: 0.8941926795969842
  inertia_scale:
  - 0.7649883399594095
  - 1.225536971666066
  - 0.7921309583197554
  thrust_coefficient_scale: 0.983287499333069
  moment_coefficient_scale: 1.0013918515576923
  motor_time_constant: 0.007991300813409458
odometry_noise:
  position: 0.007655012448675413
  velocity: 0.01074576008633738
  attitude: 0.0025317580520369844
  angular_velocity: 0.005226392684517487
  seed: 1572365597
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
