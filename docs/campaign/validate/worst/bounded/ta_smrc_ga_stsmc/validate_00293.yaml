name: validate_00293
description: sample 293 of campaign validate (seed 4242), base validate/circle_yaw
duration: 10.0
constants:
  r: 1.2
  w: 0.8
  kv: 0.6315962678257954
  fv: 0.9709634986031137
  kw: 1.035794903627697
  fw: 0.7136217517230448
  ts: 3.0109547271415438
  dx: -0.3775191812328623
  dy: -0.2824824260872561
  dz: 0.5383103039663947
  sx: -0.7838151351159184
  sy: 0.37099310357326076
  sz: 0.3264614471032732
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - 0
  yaw: 0.7*sin(0.6*t)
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
  - 0.2223790280650164
  - 0.013385039533916907
  - -0.15544232102008657
  velocity:
  - -0.0838074615827562
  - -0.2850699928575153
  - 0.0984478212823762
  attitude:
  - -0.011199519861897886
  - 0.025687760694403452
  - -0.013798479937336985
vehicle:
  mass_scale: 0.9592160834346766
  inertia_scale:
  - 0.8233470666177684
  - 0.9849862470080932
  - 1.2260597924327274
  thrust_coefficient_scale: 0.9912121194483527
  moment_coefficient_scale: 0.9587406971503372
odometry_noise:
  position: 0.0060231221516254705
  velocity: 0.013604569597390823
  attitude: 0.0013029169329193686
  angular_velocity: 0.009570293101541925
  seed: 105012855
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
