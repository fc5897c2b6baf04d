name: validate_00084
description: sample 84 of campaign validate (seed 4242), base validate/figure8_vertical
duration: 10.0
constants:
  A: 2.0
  w: 0.4
  kv: 0.0892132457237464
  fv: 0.7287240233874077
  kw: 1.0997004387839204
  fw: 1.3160399817836623
  ts: 5.545068918963597
  dx: 0.4847197116845322
  dy: -0.27864879362593575
  dz: 0.4203250816876868
  sx: 0.24909121756974817
  sy: 0.37800640550103815
  sz: 0.3948718099902053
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
  - 0.03125365594238951
  - 0.14932293407281858
  - 0.18477885625735643
  velocity:
  - 0.09007803992220825
  - 0.05669445206097628
  - 0.30372362367653927
  attitude:
  - 0.006289101437694846
  - 0.006613054586205177
  - -0.047961453776257344
vehicle:
  mass_scale: 0.9307117186166816
  inertia_scale:
  - 1.038782972036129
  - 1.0926298776875343
  - 1.2129602781541515
  thrust_coefficient_scale: 0.9901816832981394
  moment_coefficient_scale: 0.9505914994678966
odometry_noise:
  position: 0.0013854726564435605
  velocity: 0.009940413136711533
  attitude: 0.0011192354166300407
  angular_velocity: 0.00944537683437247
  seed: 1037223308
faults: []
