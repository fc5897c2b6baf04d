name: validate_00225
description: sample 225 of campaign validate (seed 4242), base validate/hover_steps
duration: 10.0
constants:
  W: 0.5
  kv: 1.1384264373710014
  fv: 1.0336788511999755
  kw: 0.4571994918186988
  fw: 1.2030580655752368
  ts: 5.727749555850216
  dx: -0.19653418810086942
  dy: -0.24523492160092236
  dz: 0.13208175746272255
  sx: -0.721820879120841
  sy: 0.06989009782151534
  sz: -0.15478313194106463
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
  - -0.03747394310114132
  - -0.14122699644042216
  - 0.10559468554648672
  velocity:
  - 0.20403924602225365
  - 0.2637167722121917
  - 0.12525718682736023
  attitude:
  - 0.025085359129513582
  - -0.004298304170510434
  - -0.00878245187445637
vehicle:
  mass_scale: 1.0631674034568332
  inertia_scale:
  - 0.8707627588909618
  - 1.237522012678149
  - 1.153814445221274
  thrust_coefficient_scale: 0.953994699049402
  moment_coefficient_scale: 1.0074642349856224
odometry_noise:
  position: 0.0029755615160404437
  velocity: 0.008533424939530297
  attitude: 8.77489988983225e-05
  angular_velocity: 0.005983783112195209
  seed: 1636226910
faults: []
