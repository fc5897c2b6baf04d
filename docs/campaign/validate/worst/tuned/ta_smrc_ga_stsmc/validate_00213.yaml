name: validate_00213
description: sample 213 of campaign validate (seed 4242), base validate/hover_steps
duration: 10.0
constants:
  W: 0.5
  kv: 0.841413969598724
  fv: 1.3274103712458258
  kw: 1.1978757063627985
  fw: 0.7899411152903222
  ts: 5.325189008881129
  dx: -0.09038317425721254
  dy: 0.5855026612730952
  dz: 0.34206583265318213
  sx: -0.7315273606303085
  sy: -0.18688688565538691
  sz: 0.4027805728124032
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
  - 0.04285229737257034
  - 0.009239044163966354
  - 0.04637393117054864
  velocity:
  - 0.03824080708198252
  - 0.4347950392885035
  - 0.24289698167080848
  attitude:
  - 0.010205648332288762
  - -0.005671362168682648
  - 0.04169969354386343
vehicle:
  mass_scale: 1.1682746760041767
  inertia_scale:
  - 1.002933835953192
  - 0.819601957367858
  - 1.0746756916678364
  thrust_coefficient_scale: 1.0183599822297738
  moment_coefficient_scale: 0.9765154438948843
odometry_noise:
  position: 0.003191051850198854
  velocity: 0.016434630006940544
  attitude: 0.0034328464642716266
  angular_velocity: 0.002980534178244572
  seed: 528222200
faults: []
