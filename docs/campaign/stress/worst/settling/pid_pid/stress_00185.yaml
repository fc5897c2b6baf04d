name: stress_00185
description: sample 185 of campaign stress (seed 9090), base stress/orbit_fast
duration: 10.0
constants:
  r: 1.0
  w: 1.0
  kv: 1.3695501280929312
  fv: 1.9213778289608363
  kw: 1.0594794839865638
  fw: 1.6205482206418655
  ts: 4.333151749207783
  dx: -0.47815373911395476
  dy: 0.2297321993571091
  dz: -0.7571161607491185
  sx: -1.178659361221325
  sy: -0.8862927936097769
  sz: -0.39117481478180693
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - 0.5*(1 - cos(0.5*t))
  yaw: w*t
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
wind:
  drag_coefficient: 0.3
  dryden:
    w20: 3.5266264014076762
    airspeed: 5.0
    heading: 0.36345754434687505
    seed: 1321215757
faults:
- rotor: 3
  time: 4.288146230210652
  efficiency: 0.6
initial_state:
  position:
  - -0.20001718479660305
  - 0.07417118608941191
  - -0.05328739084183155
  velocity:
  - -0.2681841135965366
  - 0.3561382088318145
  - 0.07630025529427083
  attitude:
  - -0.0862302451895992
  - 0.02628284089959622
  - 0.03482314941181916
vehicle:
  mass_scale: 1.0926471547805763
  inertia_scale:
  - 1.012637071146386
  - 1.3315626177099198
  - 1.0559410826058895
  thrust_coefficient_scale: 0.9883860513016133
  moment_coefficient_scale: 1.0028534119944619
  motor_time_constant: 0.011711443939238567
odometry_noise:
  position: 0.0036644455152485254
  velocity: 0.014707374935078203
  attitude: 0.0003727229563222094
  angular_velocity: 0.002366793168256272
  seed: 1003970688
