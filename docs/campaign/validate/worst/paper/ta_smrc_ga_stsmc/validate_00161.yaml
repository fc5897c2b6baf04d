name: validate_00161
description: sample 161 of campaign validate (seed 4242), base validate/climb_descend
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
  kv: 0.750076684362995
  fv: 0.7868451519280759
  kw: 1.095083456221898
  fw: 0.8462344100141492
  ts: 3.829394593223093
  dx: -0.041409883903056
  dy: 0.45673467359083275
  dz: 0.367459487038602
  sx: -0.3421266683265383
  sy: 0.19692496959640526
  sz: -0.5078477213590095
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
  - -0.03862893579649429
  - -0.01835508420310012
  - -0.035781460506521624
  velocity:
  - -0.14426582323444265
  - -0.1559342363570096
  - -0.07040004150539411
  attitude:
  - -0.025809427053355646
  - 0.06702141625942605
  - -0.03007031270853986
vehicle:
  mass_scale: 1.1621948551120318
  inertia_scale:
  - 1.2100630284536575
  - 1.150344518720258
  - 0.9528403712805824
  thrust_coefficient_scale: 0.9748274488245968
  moment_coefficient_scale: 0.988770142104367
odometry_noise:
  position: 0.0032879162153869237
  velocity: 0.0043301687647142525
  attitude: 0.00044530687186138026
  angular_velocity: 0.006482511759383145
  seed: 1237709636
faults: []
