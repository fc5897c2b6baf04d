name: train_00011
description: sample 11 of campaign train (seed 1701), base train/helix_fast
duration: 8.0
constants:
  r: 1.5
  w: 0.7
  h: 0.3
  kv: 0.9339887376716912
  fv: 1.0255202386630171
  kw: 0.10835578405785999
  fw: 0.9272652763045137
  ts: 4.971438326570421
  dx: 0.5667322957224875
  dy: 0.2391706801015976
  dz: -0.3014418122254718
  sx: 0.056174381690182074
  sy: 0.6465239578502031
  sz: 0.7126237947526304
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - h*t
  yaw: 0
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
  - -0.09587744390386485
  - 0.2516874186601174
  - 0.040326238129739136
  velocity:
  - 0.044044859030454214
  - -0.4377788930354292
  - 0.18436829480209727
  attitude:
  - 0.004568245945528088
  - -0.018645381172813027
  - -0.022644092306516598
vehicle:
  mass_scale: 0.9771456483928511
  inertia_scale:
  - 0.7758503822553282
  - 1.2038094461706257
  - 1.1385911809226792
  thrust_coefficient_scale: 0.9540817670283949
  moment_coefficient_scale: 0.9821716022086223
  motor_time_constant: 0.011310963499900937
odometry_noise:
  position: 0.0037840017849327468
  velocity: 0.011278868136338499
  attitude: 0.0031820573366939478
  angular_velocity: 0.009258893425571442
  seed: 1909979593
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
