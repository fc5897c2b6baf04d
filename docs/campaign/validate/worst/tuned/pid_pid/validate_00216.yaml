name: validate_00216
description: sample 216 of campaign validate (seed 4242), base validate/hover_steps
duration: 10.0
constants:
  W: 0.5
  kv: 1.156310355737737
  fv: 1.0952072499462648
  kw: 0.9325461257848495
  fw: 0.5923694287279038
  ts: 5.947402016902606
  dx: 0.3289638204799612
  dy: -0.5384995968715306
  dz: 0.16617071254841842
  sx: 0.1731118539062072
  sy: -0.6331828341880494
  sz: -0.1268575409079269
reference:
  kind: position
  position:
  - -0.5*0.5*(1 + tanh((t - 4.5)/W))
  - 0.6*0.5*(1 + tanh((t - 3)/W))
  - -0.4*0.5*(1 + tanh((t - 7)/W))
  yaw: 0.8*0.5*(1 + tanh((t - 5.5)/W))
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
  - 0.01095383067392973
  - -0.11075262714238693
  - 0.022556443992338346
  velocity:
  - 0.19490527594176912
  - 0.10797134690671797
  - -0.1671803132110434
  attitude:
  - -0.025342484541413347
  - -0.030082882933299335
  - -0.01370168922085866
vehicle:
  mass_scale: 1.07762780206353
  inertia_scale:
  - 0.8929003512779548
  - 1.246266367748497
  - 0.9294235208551059
  thrust_coefficient_scale: 1.046966484799235
  moment_coefficient_scale: 0.9668405305775079
odometry_noise:
  position: 0.0011621941124178325
  velocity: 0.0010159590855620525
  attitude: 0.0005024879101842036
  angular_velocity: 0.00728989424189625
  seed: 1890923127
faults: []
