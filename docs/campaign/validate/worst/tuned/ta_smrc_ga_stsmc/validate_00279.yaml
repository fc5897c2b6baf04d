name: validate_00279
description: sample 279 of campaign validate (seed 4242), base validate/circle_yaw
duration: 10.0
constants:
  r: 1.2
  w: 0.8
  kv: 0.9949714807092574
  fv: 0.5453281654481421
  kw: 0.2897799118921746
  fw: 1.356702203115709
  ts: 5.625745378404925
  dx: -0.418721572954979
  dy: -0.4307880366877038
  dz: -0.17643437497892228
  sx: -0.6450573552564823
  sy: -0.7141913113473319
  sz: -0.10949291342313194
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
  - 0.021018909988317788
  - -0.15961481775644193
  - -0.11541774385476794
  velocity:
  - -0.05689743678272363
  - -0.06057814195164096
  - -0.2664223322897314
  attitude:
  - -0.060543674473457286
  - 0.01809249013952193
  - 0.03141002356495944
vehicle:
  mass_scale: 1.1297799276719582
  inertia_scale:
  - 0.8184531031151265
  - 1.1633060407945355
  - 0.7310043432566092
  thrust_coefficient_scale: 0.9969255904701914
  moment_coefficient_scale: 1.0170095936898784
odometry_noise:
  position: 0.0004898669390988342
  velocity: 0.016026149448656192
  attitude: 0.001338586937347651
  angular_velocity: 0.003955951624091545
  seed: 988005138
faults: []
