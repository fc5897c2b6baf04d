name: helix_uncertainty_00830
description: sample 830 of campaign helix_uncertainty (seed 2025)
duration: 10.0
constants:
  r: 1.0
  w: 0.5
  h: 0.2
  kv: 1.5769333879674923
  kw: 1.40510668019706
  fv: 0.8508893012755516
  fw: 0.9767698105901218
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
  - -0.40341005561993665
  - -0.21382736933792804
  - -0.47697801490681985
vehicle:
  mass_scale: 0.896253214401228
  inertia_scale:
  - 0.7760751691153385
  - 1.195037156502938
  - 0.8536338965778323
  thrust_coefficient_scale: 1.024961190215498
  moment_coefficient_scale: 0.9949629050552531
  arm_length_scale: 0.9883103600606041
odometry_noise:
  position: 0.0002615100419341637
  velocity: 0.00772941706602641
  attitude: 0.0009102057051670163
  angular_velocity: 0.004202250477805274
  seed: 741454818
faults: []
initial_state:
  position:
  - -0.04860571946359612
  - 0.05577591688749886
  - 0.11517315004011047
  attitude:
  - -0.025775915422195577
  - -0.035092746817336484
  - -0.038325637053552665
