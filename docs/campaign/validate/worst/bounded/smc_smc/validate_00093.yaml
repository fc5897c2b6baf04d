name: validate_00093
description: sample 93 of campaign validate (seed 4242), base validate/figure8_vertical
duration: 10.0
constants:
  A: 2.0
  w: 0.4
  kv: 0.868880558670985
  fv: 1.3447743312778342
  kw: 1.0260262888931506
  fw: 0.502183926106268
  ts: 4.037728008700055
  dx: 0.5867199885814453
  dy: -0.4996452520041153
  dz: -0.5088684515317601
  sx: -0.7397607818627354
  sy: 0.19967199821833748
  sz: 0.43813436572557785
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
  - -0.04859663896557648
  - -0.0673867119489857
  - -0.24542157001701767
  velocity:
  - -0.01467582277520046
  - -0.08689712459019754
  - 0.1234565282916606
  attitude:
  - -0.0007153923660844999
  - 0.04741985836599311
  - 0.020260365245178154
vehicle:
  mass_scale: 0.9186878546509475
  inertia_scale:
  - 0.8841966037266286
  - 1.1468159648002108
  - 1.1812038628743853
  thrust_coefficient_scale: 1.0471322825047091
  moment_coefficient_scale: 1.0343718649966314
odometry_noise:
  position: 0.005303896185818828
  velocity: 0.011036677794170785
  attitude: 0.0019374399675907553
  angular_velocity: 0.003762649903408241
  seed: 1381790398
faults: []
