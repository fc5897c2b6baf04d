name: validate_00097
description: sample 97 of campaign validate (seed 4242), base validate/figure8_vertical
duration: 10.0
constants:
  A: 2.0
  w: 0.4
  kv: 0.009620851103709515
  fv: 0.9627815961087987
  kw: 0.5736187368095192
  fw: 1.4318751419803608
  ts: 5.686674536042864
  dx: 0.01987363455018154
  dy: -0.5167851398363302
  dz: -0.2592172002862142
  sx: -0.47111972663395074
  sy: -0.12683635324727638
  sz: 0.5186167669352695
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
  - -0.09629507775905066
  - 0.015450118265087963
  - 0.05325306929514924
  velocity:
  - 0.07789592338433757
  - -0.39083408113573104
  - 0.47191694152611474
  attitude:
  - -0.027041530494973154
  - -0.023426825823331606
  - 0.04509488178585682
vehicle:
  mass_scale: 1.1528859089976249
  inertia_scale:
  - 0.9469659800719491
  - 0.849616261773264
  - 1.117789445770442
  thrust_coefficient_scale: 0.9957524044417486
  moment_coefficient_scale: 1.0383488009555317
odometry_noise:
  position: 0.0034483000044772815
  velocity: 0.018411628668510573
  attitude: 0.001141340270656626
  angular_velocity: 0.006633155897659946
  seed: 1849562927
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
