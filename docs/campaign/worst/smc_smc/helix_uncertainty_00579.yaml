name: helix_uncertainty_00579
description: sample 579 of campaign helix_uncertainty (seed 2025)
duration: 10.0
constants:
  r: 1.0
  w: 0.5
  h: 0.2
  kv: 1.7525877918236594
  kw: 1.8141755812109595
  fv: 1.186936417008003
  fw: 0.5035214161125153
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
  - 0.1104036101274904
  - -1.0486275315831093
  - -0.658373154277209
vehicle:
  mass_scale: 0.8214362270462895
  inertia_scale:
  - 0.9015153184876828
  - 1.2876396372326275
  - 1.2680079600941807
  thrust_coefficient_scale: 0.9979096650656858
  moment_coefficient_scale: 1.0743926368337693
  arm_length_scale: 1.026088432443072
odometry_noise:
  position: 0.002328167418317507
  velocity: 0.006987935153358873
  attitude: 0.00043946963875215886
  angular_velocity: 0.007309121637337395
  seed: 140420218
faults:
- rotor: 1
  time: 5.0
  efficiency: 0.5
initial_state:
  position:
  - -0.0034678238103014996
  - -0.015775185954826604
  - -0.03757470929385944
  attitude:
  - 0.0206820042947696
  - -0.018928852864627678
  - -0.015078573296194853
