name: helix_uncertainty_00275
description: sample 275 of campaign helix_uncertainty (seed 2025)
duration: 10.0
constants:
  r: 1.0
  w: 0.5
  h: 0.2
  kv: 1.8583353277895167
  kw: 0.07681239184100042
  fv: 1.171941008718174
  fw: 1.0964928317795852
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
  - -0.15233797528788265
  - -0.1545835135127596
  - -0.3797844932269366
vehicle:
  mass_scale: 0.8810380083656787
  inertia_scale:
  - 0.8971101425165149
  - 1.2949907474210263
  - 1.1199850408524008
  thrust_coefficient_scale: 1.015439724728472
  moment_coefficient_scale: 0.9056270590503842
  arm_length_scale: 1.0093179754655657
odometry_noise:
  position: 4.37006819547735e-05
  velocity: 0.006049641440398049
  attitude: 0.0007268752823095246
  angular_velocity: 0.0017071544992984101
  seed: 1516985046
faults: []
initial_state:
  position:
  - -0.1261550930834364
  - -0.0012923496138758201
  - -0.0228753396194926
  attitude:
  - 0.012442445397047119
  - -0.009578767536124416
  - 0.012518507583464638
