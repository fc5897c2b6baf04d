name: validate_00092
description: sample 92 of campaign validate (seed 4242), base validate/figure8_vertical
duration: 10.0
constants:
  A: 2.0
  w: 0.4
  kv: 0.7519720062704749
  fv: 1.2772149638641606
  kw: 0.05734277077503762
  fw: 1.1896354823302553
  ts: 3.3148953892215727
  dx: 0.5174531440442857
  dy: 0.4420533086873978
  dz: 0.5440568907365225
  sx: -0.70871550381453
  sy: 0.3238522557828656
  sz: 0.7267616867522058
reference:
  kind: position
  position:
  - A*sin(w*t)
  - 0
  - A*sin(2*w*t)/4
  yaw: 0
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
  - -0.21935331645696934
  - 0.13049812403237562
  - 0.13511921904275723
  velocity:
  - -0.19312504252197527
  - -0.04033185303201929
  - -0.025784325194596714
  attitude:
  - 0.04721713963729247
  - 0.0476941828578661
  - 0.012462136203938885
vehicle:
  mass_scale: 1.12621673099088
  inertia_scale:
  - 1.1457322623215151
  - 1.0143301446535924
  - 1.2917287350667452
  thrust_coefficient_scale: 1.017234972876034
  moment_coefficient_scale: 1.0395371783449077
odometry_noise:
  position: 0.004666951430521614
  velocity: 0.003359256264047679
  attitude: 0.0020684290935465838
  angular_velocity: 0.007579366216863129
  seed: 1409904165
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
