name: train_00015
description: sample 15 of campaign train (seed 1701), base train/figure8
duration: 8.0
constants:
  A: 1.5
  w: 0.6
  kv: 1.0845853727969745
  fv: 1.349066438232951
  kw: 0.9761193418587069
  fw: 1.3549610062656443
  ts: 5.600955730491638
  dx: -0.2998383140496704
  dy: 0.5890828617791796
  dz: 0.4128489131630747
  sx: -0.6537534653071863
  sy: 0.7544784728986069
  sz: 0.4023382879272992
reference:
  kind: position
  position:
  - A*sin(w*t)
  - A*sin(2*w*t)/2
  - 0
  yaw: 0.6*sin(w*t)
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
  - 0.042106616076802994
  - -0.06158827119739921
  - 0.10857078509780581
  velocity:
  - 0.29246480015365667
  - -0.008599737996927224
  - 0.12243828825047912
  attitude:
  - 0.02934175168372951
  - -0.020184962568709976
  - -0.014789133820216366
vehicle:
  mass_scale: 1.1688566597566992
  inertia_scale:
  - 0.7995242473969597
  - 0.9526449551674614
  - 1.1695538175114328
  thrust_coefficient_scale: 1.021378324862716
  moment_coefficient_scale: 0.9717283709993922
  motor_time_constant: 0.004763345296808431
odometry_noise:
  position: 0.002630124484591824
  velocity: 0.019219313186010358
  attitude: 0.002497147351356961
  angular_velocity: 0.006252315552929554
  seed: 1985943076
faults: []
