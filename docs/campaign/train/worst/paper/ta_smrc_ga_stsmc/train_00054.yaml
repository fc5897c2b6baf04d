name: train_00054
description: sample 54 of campaign train (seed 1701), base train/hover_yaw
duration: 8.0
constants:
  W: 0.5
  kv: 0.3185413198526908
  fv: 1.299062625049777
  kw: 0.6103016752495553
  fw: 0.6321399188513174
  ts: 3.0415101373743543
  dx: 0.3088565067828838
  dy: -0.43090316949046004
  dz: -0.5640794249113393
  sx: -0.1311465225437367
  sy: -0.11663172860622095
  sz: 0.18242664281805943
reference:
  kind: position
  position:
  - 0.5*0.5*(1 + tanh((t - 4)/W))
  - 0.5*0.5*(1 + tanh((t - 4)/W))
  - 0
  yaw: 0.5*(1 + tanh((t - 2.5)/W)) - 0.5*(1 + tanh((t - 6)/W))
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
  - 0.0067272484603252206
  - 0.07522420790844365
  - 0.08843822282901782
  velocity:
  - -0.06629628571412327
  - -0.10081871124540275
  - 0.42089586103188337
  attitude:
  - -0.0328266085803154
  - 0.027569334123827737
  - 0.05345581032923315
vehicle:
  mass_scale: 0.8679439888672714
  inertia_scale:
  - 0.9649856530909369
  - 1.2127946358725368
  - 1.18907560595064
  thrust_coefficient_scale: 1.0131425272947305
  moment_coefficient_scale: 1.0274752910744616
  motor_time_constant: 0.022223037888356455
odometry_noise:
  position: 0.0051330682349231
  velocity: 0.013510500031732146
  attitude: 0.003136273106157066
  angular_velocity: 0.0015056755567220293
  seed: 2035206823
faults: []
