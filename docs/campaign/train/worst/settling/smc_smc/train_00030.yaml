name: train_00030
description: sample 30 of campaign train (seed 1701), base train/climb_yaw
duration: 8.0
constants:
  vz: 0.6
  wy: 0.4
  kv: 0.6953103662880037
  fv: 0.8808643155915412
  kw: 1.1731652941496058
  fw: 1.2867315661679675
  ts: 4.42185831840141
  dx: 0.5774822135370526
  dy: -0.05394222023577355
  dz: -0.47726626097173536
  sx: -0.5495555124193228
  sy: 0.25604671119347344
  sz: 0.6930251348789784
reference:
  kind: position
  position:
  - 0.5*(1 - cos(0.5*t))
  - 0
  - vz*t
  yaw: wy*t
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
  - 0.016524521348866696
  - 0.02184331295649105
  - -0.02429270632126207
  velocity:
  - -0.18966434217334127
  - 0.03175374390304488
  - 0.23180007391175328
  attitude:
  - -0.007036733147817521
  - 0.003036268397341778
  - -0.0430419400885922
vehicle:
  mass_scale: 0.8523583840394202
  inertia_scale:
  - 1.1020824834942822
  - 0.9246844671365134
  - 0.9593507362303408
  thrust_coefficient_scale: 1.0305380133149156
  moment_coefficient_scale: 0.9919908537442219
  motor_time_constant: 0.025823393775270723
odometry_noise:
  position: 0.0005970520448252859
  velocity: 0.017774199886838173
  attitude: 0.0025807576319915836
  angular_velocity: 0.002125113506812976
  seed: 730203819
faults: []
