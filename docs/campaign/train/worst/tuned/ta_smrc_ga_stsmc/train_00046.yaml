name: train_00046
description: sample 46 of campaign train (seed 1701), base train/hover_steps
duration: 8.0
constants:
  W: 0.5
  kv: 0.13942543301197013
  fv: 1.4414202056943173
  kw: 0.31071842075851375
  fw: 1.2557011448866318
  ts: 4.2284851747076795
  dx: -0.5545565000123688
  dy: -0.3857050675054283
  dz: -0.14762063002486336
  sx: -0.715196623566839
  sy: 0.5495044686544979
  sz: -0.2903417071846516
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
  - 0.01924979721435793
  - -0.09547301614447339
  - 0.11034643291882767
  velocity:
  - -0.5560612217521178
  - 0.09254175113724553
  - 0.008540473771360257
  attitude:
  - -0.04262395248845294
  - -0.027953368821174832
  - 0.044141692323519444
vehicle:
  mass_scale: 1.1511784074214089
  inertia_scale:
  - 0.8713991548773259
  - 1.0689870263062635
  - 1.1891143262834794
  thrust_coefficient_scale: 0.9628288533170593
  moment_coefficient_scale: 0.9688128439047642
  motor_time_constant: 0.027497005395160132
odometry_noise:
  position: 0.0012481465323510245
  velocity: 0.006177416141897219
  attitude: 0.0004608611009085848
  angular_velocity: 0.0033302348859851495
  seed: 759878062
faults: []
