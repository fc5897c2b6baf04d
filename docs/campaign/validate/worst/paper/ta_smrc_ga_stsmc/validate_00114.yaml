name: validate_00114
description: sample 114 of campaign validate (seed 4242), base validate/figure8_vertical
duration: 10.0
constants:
  A: 2.0
  w: 0.4
  kv: 0.7022196454086359
  fv: 1.2555276280568755
  kw: 0.790133082724784
  fw: 0.5857756595831941
  ts: 3.7011271783810757
  dx: 0.21510577313173251
  dy: 0.36242304426818706
  dz: -0.16988372441148675
  sx: 0.27013973982679995
  sy: -0.7896450720176397
  sz: -0.7691467657887575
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
  - -0.0053933163062984905
  - 0.04689925993377407
  - -0.10115976692541283
  velocity:
  - 0.4125928151745475
  - -0.2156460456678754
  - -0.12079988789818685
  attitude:
  - -0.0044944158737240236
  - -0.03430100237228122
  - 2.7571545406792257e-05
vehicle:
  mass_scale: 0.840231530723281
  inertia_scale:
  - 0.7213647722070362
  - 1.1774023422534348
  - 0.7261595234896331
  thrust_coefficient_scale: 1.0070835296057714
  moment_coefficient_scale: 0.9983103518716028
odometry_noise:
  position: 0.004561680761189597
  velocity: 0.005431749462676296
  attitude: 0.002470859527981878
  angular_velocity: 0.003974711416220494
  seed: 393160890
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
