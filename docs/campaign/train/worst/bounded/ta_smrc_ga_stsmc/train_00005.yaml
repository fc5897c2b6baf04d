name: train_00005
description: sample 5 of campaign train (seed 1701), base train/helix_fast
duration: 8.0
constants:
  r: 1.5
  w: 0.7
  h: 0.3
  kv: 0.695577513234063
  fv: 0.5261203711614296
  kw: 0.2260512464598217
  fw: 1.4246519662291912
  ts: 5.606579481930256
  dx: -0.35737697796833834
  dy: 0.09931533562181005
  dz: 0.48291765707683465
  sx: 0.5044936858854525
  sy: 0.28537951606294487
  sz: -0.007718663419247762
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - h*t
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
  - 0.05869789466397514
  - -0.2019181725193552
  - 0.007514634568080556
  velocity:
  - -0.0019831037916134314
  - 0.25396752447663146
  - 0.07337536957393602
  attitude:
  - -0.013831604497471428
  - -0.0012645515318345118
  - 0.03228061369237425
vehicle:
  mass_scale: 0.8328351451589515
  inertia_scale:
  - 1.1654806310504255
  - 1.2249914311928864
  - 1.2090538594645586
  thrust_coefficient_scale: 1.0436052016027815
  moment_coefficient_scale: 1.027001846099416
  motor_time_constant: 0.017604084050479488
odometry_noise:
  position: 0.0021833047936097596
  velocity: 0.019520729463840755
  attitude: 0.0015401460967063543
  angular_velocity: 0.00813727083754704
  seed: 1712115785
faults: []
