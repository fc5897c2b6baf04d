name: validate_00090
description: sample 90 of campaign validate (seed 4242), base validate/figure8_vertical
duration: 10.0
constants:
  A: 2.0
  w: 0.4
  kv: 1.0462446363997535
  fv: 1.1730135620461715
  kw: 0.45338797487139154
  fw: 0.7786518206761102
  ts: 3.7426812031342553
  dx: -0.5417839106881545
  dy: -0.3434629829130796
  dz: 0.2866469433652762
  sx: -0.5602621507129126
  sy: -0.7307120327121113
  sz: -0.23481555336760296
reference:
  kind: position
  position:
  - A*sin(w*t)
  - 0
  - A*sin(2*w*t)/4
  yaw: 0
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
  - 0.06450330832960893
  - -0.15238430892296237
  - 0.15978745802103517
  velocity:
  - -0.22374648037198855
  - -0.17337282541273694
  - -0.21196586790113964
  attitude:
  - 0.013325705804783192
  - 0.12032725683976354
  - -0.029546768620615463
vehicle:
  mass_scale: 1.0324703720271817
  inertia_scale:
  - 0.7890411459491112
  - 1.0947712205990952
  - 1.0812231921788609
  thrust_coefficient_scale: 0.9542678533390894
  moment_coefficient_scale: 1.0293884391755548
odometry_noise:
  position: 0.006980576675560278
  velocity: 0.0020582736915483024
  attitude: 0.00033735974699718765
  angular_velocity: 0.0032231420032453983
  seed: 373848494
faults: []
