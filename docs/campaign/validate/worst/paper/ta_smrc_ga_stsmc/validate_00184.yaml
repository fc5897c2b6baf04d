name: validate_00184
description: sample 184 of campaign validate (seed 4242), base validate/hover_steps
duration: 10.0
constants:
  W: 0.5
  kv: 0.6278742169622721
  fv: 0.992597962559215
  kw: 0.4005641023798382
  fw: 0.7222814531851517
  ts: 5.084651210367404
  dx: -0.4844565431249397
  dy: 0.08740923744580886
  dz: 0.12426233081566895
  sx: -0.29790847589402547
  sy: 0.45114680887381775
  sz: 0.2964232409885681
reference:
  kind: position
  position:
  - -0.5*0.5*(1 + tanh((t - 4.5)/W))
  - 0.6*0.5*(1 + tanh((t - 3)/W))
  - -0.4*0.5*(1 + tanh((t - 7)/W))
  yaw: 0.8*0.5*(1 + tanh((t - 5.5)/W))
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
  - 0.06888515910887409
  - 0.07886530208842757
  - 0.09573082894099477
  velocity:
  - -0.19337799954765983
  - 0.17765958800191425
  - -0.21461606911312822
  attitude:
  - 0.009510621840521318
  - -0.02929729163809847
  - 0.0022354182214288673
vehicle:
  mass_scale: 1.0053528946853834
  inertia_scale:
  - 0.9687256352107592
  - 1.1143088996295862
  - 0.7906635747229218
  thrust_coefficient_scale: 1.0369001673779286
  moment_coefficient_scale: 0.9578000870255944
odometry_noise:
  position: 0.008746690695174367
  velocity: 0.005572621685874575
  attitude: 0.0007525451273191893
  angular_velocity: 0.001115558028191287
  seed: 1443857077
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
