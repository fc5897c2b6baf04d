name: validate_00180
description: sample 180 of campaign validate (seed 4242), base validate/hover_steps
duration: 10.0
constants:
  W: 0.5
  kv: 0.0811945227399554
  fv: 0.9088846864618249
  kw: 1.1729346715809794
  fw: 1.3604063521121956
  ts: 5.323195788331899
  dx: 0.10643441979996593
  dy: -0.5234051864363151
  dz: -0.07126582775995172
  sx: 0.12794593293645762
  sy: 0.09160761801111439
  sz: 0.6236336371856068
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
  - kw*ln(1 + t)
  - kw*ln(1 + t)
  - kw*ln(1 + 2*t)
initial_state:
  position:
  - 0.10387544496175925
  - 0.022048044443837643
  - -0.030574194147960383
  velocity:
  - -0.0876376803423034
  - 0.11715112779908055
  - -0.10023133922731833
  attitude:
  - -0.02299519255456035
  - 0.053086373028086845
  - 0.017196280386398033
vehicle:
  mass_scale: 0.8486273353422678
  inertia_scale:
  - 0.7323798446864148
  - 0.751670816358348
  - 0.9139972858109418
  thrust_coefficient_scale: 1.0218319911927023
  moment_coefficient_scale: 1.0327367808807626
odometry_noise:
  position: 0.008657728717970319
  velocity: 0.016659067961181842
  attitude: 0.001579372060667904
  angular_velocity: 0.004563682636851316
  seed: 557237896
faults: []
