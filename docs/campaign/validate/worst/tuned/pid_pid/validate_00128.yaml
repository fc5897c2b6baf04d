name: validate_00128
description: sample 128 of campaign validate (seed 4242), base validate/climb_descend
duration: 10.0
reference:
  kind: position
  position:
  - 0.4*t
  - 0
  - 1.5*(1 - cos(0.5*t))
  yaw: -0.3*t
metrics:
  transient: 2.0
constants:
  kv: 0.8650988872023047
  fv: 0.5178300803436223
  kw: 1.001940133787722
  fw: 1.119169646694748
  ts: 4.903036168803069
  dx: 0.4612700869427647
  dy: -0.5200121336884422
  dz: -0.22267077230840165
  sx: 0.5918948994755728
  sy: 0.4115793922780324
  sz: 0.28326015817499917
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
  - 0.014350861576070585
  - -0.02868097462129592
  - 0.04272789225173531
  velocity:
  - -0.11358563590628401
  - 0.17493875615417998
  - 0.3337605731182108
  attitude:
  - 0.016435395961793765
  - -0.025445469766503064
  - 0.01711854039118435
vehicle:
  mass_scale: 1.116254132153642
  inertia_scale:
  - 1.0782959150730582
  - 0.9399501136259094
  - 0.7950781208262439
  thrust_coefficient_scale: 0.9900931649517566
  moment_coefficient_scale: 1.0199886210420068
odometry_noise:
  position: 0.006013078601148672
  velocity: 0.01788693015394596
  attitude: 0.0009541087958606197
  angular_velocity: 0.002923012998306499
  seed: 1962589784
faults:
- rotor: 4
  time: 5.0
  efficiency: 0.7
