name: validate_00068
description: sample 68 of campaign validate (seed 4242), base validate/figure8_vertical
duration: 10.0
constants:
  A: 2.0
  w: 0.4
  kv: 0.26859331424050914
  fv: 0.6034729694020271
  kw: 1.1869764906338292
  fw: 0.7296417120939028
  ts: 5.2638153990582985
  dx: 0.14528777434599205
  dy: -0.023694352868340318
  dz: -0.15755193922512278
  sx: 0.19108090963383384
  sy: -0.011244634617130655
  sz: 0.4704951250116127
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
  - -0.04483891724939314
  - 0.01513819697887006
  - 0.07852929954494765
  velocity:
  - -0.18885927043681733
  - -0.4890599101464379
  - -0.001006777049809925
  attitude:
  - -0.024067263296074913
  - 0.013021724616591781
  - 0.0004869340357791766
vehicle:
  mass_scale: 1.0129880707676984
  inertia_scale:
  - 1.268784392227742
  - 1.0919307374691658
  - 1.291776454490514
  thrust_coefficient_scale: 0.9788599193163278
  moment_coefficient_scale: 1.0184084923682024
odometry_noise:
  position: 0.0057464319858492865
  velocity: 0.01524535969029775
  attitude: 0.0031068739590296335
  angular_velocity: 0.004102932780277041
  seed: 641037073
faults:
- rotor: 4
  time: 5.0
  efficiency: 0.7
