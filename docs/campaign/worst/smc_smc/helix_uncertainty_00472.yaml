name: helix_uncertainty_00472
description: sample 472 of campaign helix_uncertainty (seed 2025)
duration: 10.0
constants:
  r: 1.0
  w: 0.5
  h: 0.2
  kv: 1.5034096477848353
  kw: 1.3501285612952536
  fv: 0.9068788603468092
  fw: 0.8498279199760241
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
  - -0.13716226119408031
  - 0.22170370065805498
  - 0.009251634098636524
vehicle:
  mass_scale: 1.0042539545894476
  inertia_scale:
  - 0.8986036405955479
  - 1.290887877498246
  - 0.8590712034676758
  thrust_coefficient_scale: 0.9714357063425696
  moment_coefficient_scale: 0.9959464061117521
  arm_length_scale: 0.9585200446584036
odometry_noise:
  position: 0.0023258505279533485
  velocity: 0.006776014560634808
  attitude: 0.0005853131586328888
  angular_velocity: 0.001509833380604112
  seed: 486204791
faults:
- rotor: 1
  time: 5.0
  efficiency: 0.5
initial_state:
  position:
  - -0.03871383186098068
  - -0.0572357201929959
  - 0.026876247038041284
  attitude:
  - 0.032136240434521575
  - -0.03948996795384644
  - -0.029481225174288538
