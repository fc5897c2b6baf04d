name: validate_00261
description: sample 261 of campaign validate (seed 4242), base validate/circle_yaw
duration: 10.0
constants:
  r: 1.2
  w: 0.8
  kv: 0.9496595805528505
  fv: 0.8661641803480574
  kw: 0.7964733119810761
  fw: 0.8255304831446252
  ts: 5.569107453365144
  dx: -0.16738308395401663
  dy: 0.5641741885549142
  dz: -0.09556188380610142
  sx: 0.5783265373262647
  sy: 0.23682621345125132
  sz: -0.6903095954413268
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
  - kw*ln(1 + t)
  - kw*ln(1 + t)
  - kw*ln(1 + 2*t)
initial_state:
  position:
  - -0.09650363213916792
  - 0.06853516254642995
  - 0.017880859173360464
  velocity:
  - -0.20541607711151247
  - -0.09837601548656492
  - 0.018668319477308883
  attitude:
  - 0.007969870686635865
  - -0.04192638892222962
  - 0.0068253065851916995
vehicle:
  mass_scale: 1.171449635707706
  inertia_scale:
  - 1.2406143796030618
  - 1.0484782743244043
  - 1.1529944786098831
  thrust_coefficient_scale: 0.9721120889675807
  moment_coefficient_scale: 1.0362515198116682
odometry_noise:
  position: 0.002862219379711004
  velocity: 0.005809535879241525
  attitude: 0.00036909704154161025
  angular_velocity: 0.0010011077451384332
  seed: 1478610615
faults: []
