name: validate_00127
description: sample 127 of campaign validate (seed 4242), base validate/climb_descend
duration: 10.0
reference:
  kind: position
  position:
  - 0.4*t
  - 0
  - 1.5*(1 - cos(0.5*t))
  yaw: -0.3*t
metrics:
  transient: 2.0
constants:
  kv: 1.0716580709331125
  fv: 0.5520221130432341
  kw: 0.28183424350389713
  fw: 1.429658950703601
  ts: 4.838031577823411
  dx: -0.5737060545520695
  dy: 0.25432363438739436
  dz: -0.21544047862176008
  sx: 0.4820248732195629
  sy: 0.5692564727325677
  sz: -0.13768571480405178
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
  - -0.15127475638434495
  - -0.05737486783287471
  - -0.17552856365301614
  velocity:
  - -0.43951134698645256
  - 0.1255166591618084
  - 0.09252328397830868
  attitude:
  - -0.07375364174924404
  - 0.017161767536545258
  - 0.0027870928841252237
vehicle:
  mass_scale: 1.1985009386455228
  inertia_scale:
  - 1.0632314731966637
  - 1.1980068261204275
  - 1.034070805810562
  thrust_coefficient_scale: 0.974525121617063
  moment_coefficient_scale: 0.974881489429278
odometry_noise:
  position: 0.009638160257959275
  velocity: 0.018244259664265065
  attitude: 0.0016089619411186183
  angular_velocity: 0.00019214997813058688
  seed: 366585066
faults: []
