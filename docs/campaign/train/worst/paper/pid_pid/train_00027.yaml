name: train_00027
description: sample 27 of campaign train (seed 1701), base train/hover_steps
duration: 8.0
constants:
  W: 0.5
  kv: 0.9944993712046654
  fv: 0.5147971418890375
  kw: 0.28235490466160645
  fw: 0.7908777564114913
  ts: 5.819198491162312
  dx: -0.28356872749434553
  dy: -0.13112897622442848
  dz: 0.1418987705708168
  sx: -0.5897113280878958
  sy: 0.5423866659771501
  sz: -0.699263375194404
reference:
  kind: position
  position:
  - 0.8*0.5*(1 + tanh((t - 3)/W))
  - -0.5*0.5*(1 + tanh((t - 5)/W))
  - 0.5*0.5*(1 + tanh((t - 4)/W))
  yaw: 0.5*0.5*(1 + tanh((t - 5.5)/W))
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
  - -0.20325974412929268
  - -0.017138343729110595
  - -0.20668630663146229
  velocity:
  - -0.0396039829029493
  - -0.1679977794195515
  - -0.31042442848160956
  attitude:
  - 0.013247600271502628
  - 0.03698016762552106
  - -0.013953639036009866
vehicle:
  mass_scale: 1.1044202039639592
  inertia_scale:
  - 0.7410569005573586
  - 0.8897047693215391
  - 0.9791560796171787
  thrust_coefficient_scale: 0.9772161843114319
  moment_coefficient_scale: 1.0308229358896137
odometry_noise:
  position: 0.0026044387489846466
  velocity: 0.018484867414627085
  attitude: 0.0017546209279175125
  angular_velocity: 0.00035901191745690397
  seed: 1496325893
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
