name: validate_00101
description: sample 101 of campaign validate (seed 4242), base validate/figure8_vertical
duration: 10.0
constants:
  A: 2.0
  w: 0.4
  kv: 0.29822480714512134
  fv: 1.0928962272676808
  kw: 0.7375827993984015
  fw: 0.9002088865500487
  ts: 3.7511449215904844
  dx: -0.1453526748523895
  dy: -0.3832567205105524
  dz: -0.09499230877447484
  sx: -0.24520417228084224
  sy: 0.5183744544184192
  sz: -0.47964374660463066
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
  - kw*ln(1 + t)
  - kw*ln(1 + t)
  - kw*ln(1 + 2*t)
initial_state:
  position:
  - -0.24872905099645093
  - 0.0948066487516997
  - -0.09907510215115797
  velocity:
  - 0.07267528511708275
  - -0.0840903212572014
  - 0.17560419771982144
  attitude:
  - 0.0005452582053358129
  - -0.012963202533537575
  - -0.001977216063524302
vehicle:
  mass_scale: 1.0324125809265994
  inertia_scale:
  - 0.9395716039719431
  - 1.2579180170795237
  - 0.8639061488030257
  thrust_coefficient_scale: 1.030510859124453
  moment_coefficient_scale: 1.0102474044565906
odometry_noise:
  position: 0.009013977076965484
  velocity: 0.012256525002861491
  attitude: 0.0005573528084760035
  angular_velocity: 0.0003393711674940625
  seed: 1291785985
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
