name: helix_uncertainty_00268
description: sample 268 of campaign helix_uncertainty (seed 2025)
duration: 10.0
constants:
  r: 1.0
  w: 0.5
  h: 0.2
  kv: 0.9417623722186386
  kw: 1.2641710454010435
  fv: 0.7548148961228113
  fw: 1.4272656410446882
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
  - -0.8749688798793466
  - 0.9187121091251961
  - -0.21875787592009613
vehicle:
  mass_scale: 1.11729411615648
  inertia_scale:
  - 0.8077607594736929
  - 0.7948394972195288
  - 0.7451244400327045
  thrust_coefficient_scale: 0.9034304889395293
  moment_coefficient_scale: 1.0700213436360198
  arm_length_scale: 0.9891469459070064
odometry_noise:
  position: 0.00017165356373478202
  velocity: 0.001301346906108103
  attitude: 0.0013488248542574666
  angular_velocity: 0.0036573451300620976
  seed: 789902271
faults:
- rotor: 1
  time: 5.0
  efficiency: 0.5
initial_state:
  position:
  - 0.008350642241289384
  - -0.027372793421324718
  - -0.006700241840460062
  attitude:
  - -0.00032933839843348356
  - -0.021948153625750165
  - -0.003345399993102819
