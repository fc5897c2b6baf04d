name: helix_uncertainty_00536
description: sample 536 of campaign helix_uncertainty (seed 2025)
duration: 10.0
constants:
  r: 1.0
  w: 0.5
  h: 0.2
  kv: 1.2285609289304924
  kw: 1.446085770356782
  fv: 0.8216586063110008
  fw: 1.2207763881925735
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
  - -0.618367746381737
  - -0.24426133188369104
  - 0.4206701187138653
vehicle:
  mass_scale: 0.8223693628943346
  inertia_scale:
  - 0.7113719923669988
  - 1.2921225488157937
  - 0.9392349163433202
  thrust_coefficient_scale: 0.9202666449105552
  moment_coefficient_scale: 0.9688682803698982
  arm_length_scale: 1.0093298518457663
odometry_noise:
  position: 0.0016934602838589818
  velocity: 0.008634212266756588
  attitude: 3.55846128996673e-05
  angular_velocity: 0.0026337783117968204
  seed: 986985885
faults: []
initial_state:
  position:
  - 0.021162026472922407
  - 0.056661017342391484
  - -0.05745074086448865
  attitude:
  - 0.012471955685072677
  - 0.031007765229412097
  - 0.03366091689552187
