name: validate_00054
description: sample 54 of campaign validate (seed 4242), base validate/helix_heading
duration: 10.0
constants:
  r: 2.0
  w: 0.35
  h: 0.1
  kv: 0.7511587875178342
  fv: 0.5824109456863775
  kw: 1.0320528560971096
  fw: 0.7763480511368498
  ts: 5.613314355922536
  dx: 0.20862448299930703
  dy: 0.11843916741486948
  dz: 0.4846167196103185
  sx: -0.05685454132530321
  sy: 0.5711954146135352
  sz: 0.14966978871288195
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - h*t
  yaw: w*t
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
  - -0.007717578370754989
  - 0.004366378682386724
  - -0.00926977580966052
  velocity:
  - 0.07171651099213182
  - 0.04665268387983973
  - -0.4192555787131833
  attitude:
  - -0.024543478243945434
  - -0.003462241109935844
  - -0.02286017286910064
vehicle:
  mass_scale: 1.1506215227036853
  inertia_scale:
  - 1.0289923425210403
  - 0.9918337205877644
  - 1.209598961600955
  thrust_coefficient_scale: 0.9705315607716687
  moment_coefficient_scale: 0.9578893705717426
odometry_noise:
  position: 0.005593844480055474
  velocity: 0.01651999970614225
  attitude: 0.0031503561626242916
  angular_velocity: 0.004585077860416422
  seed: 609480504
faults: []
