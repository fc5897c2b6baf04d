name: validate_00098
description: sample 98 of campaign validate (seed 4242), base validate/figure8_vertical
duration: 10.0
constants:
  A: 2.0
  w: 0.4
  kv: 1.1288153871605373
  fv: 0.5017330315781231
  kw: 0.7461953316444069
  fw: 0.9552046607787563
  ts: 4.393816270662994
  dx: -0.514706445918974
  dy: 0.2940325801111614
  dz: 0.0223234891796541
  sx: 0.7647763645363133
  sy: -0.14131254373052737
  sz: -0.5978604512183833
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
  - -0.057207479463688676
  - -0.014375967416771045
  - 0.08128815257429191
  velocity:
  - -0.02343495927881073
  - 0.02521586815499662
  - 0.2876463613192629
  attitude:
  - 0.0214535216746912
  - -0.007755289384945437
  - -0.05363376593433998
vehicle:
  mass_scale: 1.0389993691466053
  inertia_scale:
  - 0.8418741000419445
  - 0.997961360913159
  - 1.2057576832696508
  thrust_coefficient_scale: 0.9970380623488614
  moment_coefficient_scale: 0.9718056250901754
odometry_noise:
  position: 0.00799451116264014
  velocity: 0.010352203035772693
  attitude: 0.003359807346920954
  angular_velocity: 0.009130442959017226
  seed: 1052305935
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
