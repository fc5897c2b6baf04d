name: validate_00064
description: sample 64 of campaign validate (seed 4242), base validate/figure8_vertical
duration: 10.0
constants:
  A: 2.0
  w: 0.4
  kv: 0.9137781320895466
  fv: 0.763652582723714
  kw: 0.26247013816572357
  fw: 1.4218232689334265
  ts: 5.162028860682101
  dx: 0.30196977806693825
  dy: -0.23031549608212792
  dz: 0.4349659229813757
  sx: -0.3966509426304198
  sy: 0.6860151610224372
  sz: -0.7897654782297319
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
  - kw*(0.2 + 0.2*sin(fw*t))
  - kw*(0.15 + 0.1*sin(fw*t))
  - kw*0.1*sin(fw*t)
initial_state:
  position:
  - -0.11347667004268545
  - 0.08552084989431441
  - 0.0063341510875155735
  velocity:
  - -0.21900446993073272
  - 0.016407056506056193
  - 0.12277984552697091
  attitude:
  - -0.0006563331768866266
  - -0.05063797209326277
  - -0.028675378989627864
vehicle:
  mass_scale: 1.106434684548956
  inertia_scale:
  - 1.1567702335325591
  - 1.1860357721342927
  - 1.0242197254406957
  thrust_coefficient_scale: 0.9790122815345607
  moment_coefficient_scale: 0.9546804256251902
odometry_noise:
  position: 0.007425199689582411
  velocity: 0.012854677749100736
  attitude: 0.0011254115801459387
  angular_velocity: 5.7583034687014316e-05
  seed: 487541925
faults: []
