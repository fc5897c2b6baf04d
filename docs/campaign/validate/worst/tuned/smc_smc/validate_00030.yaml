name: validate_00030
description: sample 30 of campaign validate (seed 4242), base validate/helix_heading
duration: 10.0
constants:
  r: 2.0
  w: 0.35
  h: 0.1
  kv: 0.9501199888287284
  fv: 1.0903604768243835
  kw: 1.051848013204736
  fw: 1.4143977570036828
  ts: 3.8065311151769112
  dx: -0.2550734003074964
  dy: -0.49374882637359185
  dz: -0.24582696786994457
  sx: -0.39793790528608625
  sy: -0.7293667497885059
  sz: -0.1714373995345605
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - h*t
  yaw: w*t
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
  - -0.059153259304342176
  - -0.13807911030421316
  - -0.1807559458269453
  velocity:
  - -0.16843543051387014
  - -0.1834606650524532
  - -0.17870488833767392
  attitude:
  - 0.043139287070004424
  - 0.020534181672544057
  - 0.006271784528093831
vehicle:
  mass_scale: 1.064145289820104
  inertia_scale:
  - 1.2920205301447414
  - 0.9421087707831703
  - 0.9130095481769196
  thrust_coefficient_scale: 0.9572112530454011
  moment_coefficient_scale: 1.0127519516963948
odometry_noise:
  position: 0.0018351535341182001
  velocity: 0.0008846688295659111
  attitude: 0.0004104527454123283
  angular_velocity: 0.0042713698254602485
  seed: 1606822649
faults: []
