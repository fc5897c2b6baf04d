name: validate_00027
description: sample 27 of campaign validate (seed 4242), base validate/helix_heading
duration: 10.0
constants:
  r: 2.0
  w: 0.35
  h: 0.1
  kv: 0.33018410903629186
  fv: 1.453986359852687
  kw: 0.011936704076674952
  fw: 0.9399971043633945
  ts: 4.39679798385363
  dx: -0.05833111990962403
  dy: -0.5800230588406349
  dz: 0.4218728077268844
  sx: -0.6715614501592152
  sy: -0.3170934540514491
  sz: -0.5429073643331932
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
  - kw*(0.2 + 0.2*sin(fw*t))
  - kw*(0.15 + 0.1*sin(fw*t))
  - kw*0.1*sin(fw*t)
initial_state:
  position:
  - 0.13337977978091664
  - 0.09772442877382259
  - -0.1086298045796072
  velocity:
  - 0.37533738337032657
  - 0.24254098050237394
  - -0.28726386131562315
  attitude:
  - -0.008213685190058136
  - 0.02659051929948528
  - 0.020560932175574663
vehicle:
  mass_scale: 1.0363507285805966
  inertia_scale:
  - 1.1917283660780462
  - 0.8610555418730782
  - 0.9016898591527287
  thrust_coefficient_scale: 1.0366573595604476
  moment_coefficient_scale: 1.0146083715191732
odometry_noise:
  position: 0.00597955654234735
  velocity: 0.011914065784124846
  attitude: 0.000538977037199567
  angular_velocity: 0.005268766147018386
  seed: 931791270
faults:
- rotor: 4
  time: 5.0
  efficiency: 0.7
