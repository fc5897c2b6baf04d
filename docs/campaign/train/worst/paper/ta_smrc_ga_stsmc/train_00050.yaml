name: train_00050
description: sample 50 of campaign train (seed 1701), base train/hover_yaw
duration: 8.0
constants:
  W: 0.5
  kv: 0.14372192546072302
  fv: 0.6363523167833092
  kw: 0.8257033748773789
  fw: 0.5754324445854888
  ts: 4.938194265396333
  dx: -0.36755528624742134
  dy: 0.5960341400343777
  dz: 0.44890732745164275
  sx: 0.7341624047564455
  sy: 0.42792936545671645
  sz: 0.3513528659122718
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
  - kw*(0.2 + 0.2*sin(fw*t))
  - kw*(0.15 + 0.1*sin(fw*t))
  - kw*0.1*sin(fw*t)
initial_state:
  position:
  - -0.10598338575421362
  - 0.01900510538852821
  - 0.07564974041689095
  velocity:
  - -0.1114906712678998
  - -0.07445928688693042
  - 0.19683152464260448
  attitude:
  - 0.008858822842121172
  - -0.03338360240767015
  - -0.012328646145589442
vehicle:
  mass_scale: 1.1554088844269446
  inertia_scale:
  - 1.10041860066599
  - 0.9542551789713289
  - 1.0703041634948454
  thrust_coefficient_scale: 1.0013254903192224
  moment_coefficient_scale: 1.024471703772204
  motor_time_constant: 0.02828402260598291
odometry_noise:
  position: 0.004315642788854328
  velocity: 0.004094582298919041
  attitude: 0.002310516243072068
  angular_velocity: 0.009273979361164484
  seed: 1095619676
faults: []
