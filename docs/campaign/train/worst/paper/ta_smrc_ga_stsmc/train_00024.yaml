name: train_00024
description: sample 24 of campaign train (seed 1701), base train/hover_steps
duration: 8.0
constants:
  W: 0.5
  kv: 1.1995899735117994
  fv: 1.1385318893973502
  kw: 1.0143220045295545
  fw: 1.1471385596281465
  ts: 3.92093837436723
  dx: 0.31656926372888206
  dy: 0.5875355701396322
  dz: -0.13037694346426887
  sx: 0.21622591570244376
  sy: 0.46303345450330036
  sz: -0.7493357778244376
reference:
  kind: position
  position:
  - 0.8*0.5*(1 + tanh((t - 3)/W))
  - -0.5*0.5*(1 + tanh((t - 5)/W))
  - 0.5*0.5*(1 + tanh((t - 4)/W))
  yaw: 0.5*0.5*(1 + tanh((t - 5.5)/W))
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
initial_state:
  position:
  - 0.08089671055590938
  - 0.07814096462030194
  - 0.056174421208484863
  velocity:
  - -0.1052036274077093
  - -0.11727773091006483
  - 0.2799296612574162
  attitude:
  - 0.06726930263777722
  - 0.010989850738319797
  - -0.020399651970116197
vehicle:
  mass_scale: 1.0911451702914676
  inertia_scale:
  - 1.1037569752858367
  - 1.1793411927087796
  - 1.198948775753198
  thrust_coefficient_scale: 0.9676253268302267
  moment_coefficient_scale: 0.9618896770246911
odometry_noise:
  position: 0.0037819975237524685
  velocity: 0.017641156146284833
  attitude: 0.0033880085492776395
  angular_velocity: 0.002917712303165471
  seed: 2145571096
faults:
- rotor: 4
  time: 5.0
  efficiency: 0.7
