name: validate_00283
description: sample 283 of campaign validate (seed 4242), base validate/circle_yaw
duration: 10.0
constants:
  r: 1.2
  w: 0.8
  kv: 0.9256361451015475
  fv: 1.0207985213416046
  kw: 0.37440153276405413
  fw: 1.0228957372578926
  ts: 3.5885356867127616
  dx: 0.37655320039717066
  dy: 0.057367708716108856
  dz: -0.5872091934441251
  sx: 0.25033684060995975
  sy: 0.3291865895273083
  sz: -0.36146745533701935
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
  - kw*(0.2 + 0.2*sin(fw*t))
  - kw*(0.15 + 0.1*sin(fw*t))
  - kw*0.1*sin(fw*t)
initial_state:
  position:
  - 0.2247621487083698
  - -0.018237619154644513
  - -0.006114375098545264
  velocity:
  - -0.420861906879175
  - -0.01608311485675344
  - 0.07296302754691313
  attitude:
  - 0.03903375570226695
  - 0.049074940366849555
  - -0.040860979178958444
vehicle:
  mass_scale: 1.10181140045599
  inertia_scale:
  - 1.095049748037243
  - 1.0145631835249378
  - 0.9082815498351471
  thrust_coefficient_scale: 0.9979921602513936
  moment_coefficient_scale: 0.9565297418921609
odometry_noise:
  position: 0.0019436498753374986
  velocity: 0.012816569002848173
  attitude: 0.0030355193782906575
  angular_velocity: 0.003059167796662885
  seed: 212425195
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
