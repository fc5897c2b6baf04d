name: validate_00031
description: sample 31 of campaign validate (seed 4242), base validate/helix_heading
duration: 10.0
constants:
  r: 2.0
  w: 0.35
  h: 0.1
  kv: 0.37723144924715596
  fv: 1.4363422726620483
  kw: 1.073528230748671
  fw: 1.1129401212334256
  ts: 4.925476906771414
  dx: 0.271504166619975
  dy: 0.316833766272525
  dz: 0.5736744819507317
  sx: -0.08256254404310293
  sy: 0.5023937259979747
  sz: -0.28155449164640645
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
  - kw*ln(1 + t)
  - kw*ln(1 + t)
  - kw*ln(1 + 2*t)
initial_state:
  position:
  - -0.12449010360412294
  - 0.06574690976371217
  - -0.14411928712496877
  velocity:
  - 0.02559589017246537
  - -0.03596406467460216
  - -0.33898019135078145
  attitude:
  - -0.0014400360039235503
  - -0.010756453227684506
  - 0.014390016950051657
vehicle:
  mass_scale: 1.1599396167678746
  inertia_scale:
  - 0.8579504899582844
  - 0.7989962644900814
  - 0.85568161157625
  thrust_coefficient_scale: 0.9654153415301285
  moment_coefficient_scale: 1.0281790944235663
odometry_noise:
  position: 0.0001691752485453857
  velocity: 0.001014342289056671
  attitude: 0.0004656723837815937
  angular_velocity: 0.005042157120430081
  seed: 1036850375
faults: []
