name: helix_uncertainty_00515
description: sample 515 of campaign helix_uncertainty (seed 2025)
duration: 10.0
constants:
  r: 1.0
  w: 0.5
  h: 0.2
  kv: 1.7085854163145924
  kw: 1.2856936142324757
  fv: 0.510198878911647
  fw: 0.5627372034382593
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - h*t
  yaw: 0
disturbance:
  acceleration:
  - kv*0.5*sin(fv*0.5*t)
  - kv*0.5*cos(fv*0.3*t + pi/4)
  - kv*0.2
  angular_acceleration:
  - kw*(0.2 + 0.2*sin(fw*t))
  - kw*(0.15 + 0.1*sin(fw*t))
  - kw*0.1*sin(fw*t)
metrics:
  transient: 2.0
wind:
  drag_coefficient: 0.2
  velocity:
  - 0.10116637834908959
  - 0.4037831822709494
  - -0.7696079554577111
vehicle:
  mass_scale: 1.1809153439794966
  inertia_scale:
  - 0.8476129549056305
  - 1.223263040465362
  - 0.8194556666026835
  thrust_coefficient_scale: 1.0115889954680735
  moment_coefficient_scale: 0.9932877760535103
  arm_length_scale: 1.000468018290875
odometry_noise:
  position: 0.002122518164338691
  velocity: 0.005731315782641562
  attitude: 0.0018913385975319768
  angular_velocity: 0.0024149076666459737
  seed: 981578518
faults:
- rotor: 1
  time: 5.0
  efficiency: 0.5
initial_state:
  position:
  - 0.03348090047417513
  - -0.027064396027988
  - 0.0376596436987495
  attitude:
  - 0.0017442850183488532
  - 0.02378137929768335
  - -0.00849261750018813
