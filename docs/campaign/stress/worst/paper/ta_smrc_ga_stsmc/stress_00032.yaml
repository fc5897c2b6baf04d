name: stress_00032
description: sample 32 of campaign stress (seed 9090), base stress/lemniscate_climb
duration: 10.0
constants:
  a: 1.8
  w: 0.5
  kv: 1.0952618780276113
  fv: 0.952359614067142
  kw: 1.22375523940554
  fw: 1.4282545974941938
  ts: 5.097688900952582
  dx: -0.4097404528988611
  dy: -0.2284957235406132
  dz: -0.5387164581169254
  sx: -0.11947156389392344
  sy: 0.1079442706422944
  sz: -0.8095350632165251
reference:
  kind: position
  position:
  - a*sin(w*t)
  - 0.5*a*sin(2*w*t)
  - 0.15*t + 0.4*sin(w*t)**2
  yaw: 0.5*sin(0.4*t)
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
wind:
  drag_coefficient: 0.3
  dryden:
    w20: 5.388688015447904
    airspeed: 5.0
    heading: 2.946457353394526
    seed: 1320807398
faults:
- rotor: 1
  time: 4.217195559594929
  efficiency: 1.0
initial_state:
  position:
  - 0.24687102164883734
  - 0.13766573246506383
  - -0.10051256728079752
  velocity:
  - 0.2586417042169459
  - 0.15902997604762883
  - 0.010476333798271247
  attitude:
  - 0.03558367341662096
  - -0.030786997326357465
  - 0.018564134450453535
vehicle:
  mass_scale: 1.0483820189679176
  inertia_scale:
  - 0.8218279071329484
  - 0.9419134126725603
  - 1.2565990331646788
  thrust_coefficient_scale: 1.0676353935097342
  moment_coefficient_scale: 0.9823202597996502
  motor_time_constant: 0.03184086115513392
odometry_noise:
  position: 0.0030105385147902552
  velocity: 0.014589572723253553
  attitude: 0.00433175522056878
  angular_velocity: 0.0013609959930743877
  seed: 1432152530
