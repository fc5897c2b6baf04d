name: validate_00260
description: sample 260 of campaign validate (seed 4242), base validate/circle_yaw
duration: 10.0
constants:
  r: 1.2
  w: 0.8
  kv: 0.5911333093323914
  fv: 0.8324299234509047
  kw: 1.174296978319568
  fw: 0.7192614755115702
  ts: 3.913432881643354
  dx: -0.07233272575582173
  dy: 0.3802628764304764
  dz: 0.06857601845494199
  sx: 0.004654001097266103
  sy: -0.3891387769970631
  sz: -0.5579212433445708
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - 0
  yaw: 0.7*sin(0.6*t)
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
  - -0.049751163369217345
  - 0.19585959191525049
  - 0.013976801361021857
  velocity:
  - -0.0670628480896843
  - 0.04506086860324738
  - -0.05266047658245246
  attitude:
  - 0.015903266230229675
  - 0.027492600134860434
  - 0.002754842493161018
vehicle:
  mass_scale: 0.8124510952604066
  inertia_scale:
  - 1.0993587252388262
  - 1.1408418792717543
  - 0.9933470057769133
  thrust_coefficient_scale: 1.0306804402904013
  moment_coefficient_scale: 0.9710833621674839
odometry_noise:
  position: 0.007926502466717751
  velocity: 0.0075985041527537114
  attitude: 0.002305727059420287
  angular_velocity: 0.0045213937350163935
  seed: 982428944
faults: []
