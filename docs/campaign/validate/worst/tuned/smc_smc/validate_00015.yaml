name: validate_00015
description: sample 15 of campaign validate (seed 4242), base validate/helix_heading
duration: 10.0
constants:
  r: 2.0
  w: 0.35
  h: 0.1
  kv: 0.43928069310233125
  fv: 1.4436697830765985
  kw: 1.0028926095189903
  fw: 1.4313114244408602
  ts: 5.784368635131031
  dx: 0.4554063790045427
  dy: -0.41640640961219266
  dz: 0.3860396530882946
  sx: 0.7719690249322817
  sy: 0.4111500194511346
  sz: -0.5203352684215947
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
  - kw*(0.2 + 0.2*sin(fw*t))
  - kw*(0.15 + 0.1*sin(fw*t))
  - kw*0.1*sin(fw*t)
initial_state:
  position:
  - -0.006267321124486669
  - -0.0073832332858695116
  - 0.031270828037228596
  velocity:
  - -0.21741527744641076
  - -0.15118109630618187
  - -0.15353879194704922
  attitude:
  - 0.021040842156540205
  - -0.05687071514295393
  - 0.032786378195708905
vehicle:
  mass_scale: 1.184578076359558
  inertia_scale:
  - 0.9162772656147512
  - 0.9889453119428823
  - 0.8803599630965291
  thrust_coefficient_scale: 0.9642765318268385
  moment_coefficient_scale: 0.9660055775046439
odometry_noise:
  position: 0.004444152098493945
  velocity: 0.0003151882108667681
  attitude: 0.0025080717517528776
  angular_velocity: 0.002445530848384033
  seed: 474165085
faults:
- rotor: 4
  time: 5.0
  efficiency: 0.7
