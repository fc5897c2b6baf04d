name: train_00001
description: sample 1 of campaign train (seed 1701), base train/helix_fast
duration: 8.0
constants:
  r: 1.5
  w: 0.7
  h: 0.3
  kv: 0.40102575569768784
  fv: 1.0284613581996966
  kw: 0.44417484828259224
  fw: 1.068207456275315
  ts: 5.484546079887986
  dx: 0.4185424057519035
  dy: 0.4007299992996193
  dz: 0.4673135464482673
  sx: 0.4880615818574858
  sy: 0.5806429028569253
  sz: 0.6031554503648608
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
  - kw*ln(1 + t)
  - kw*ln(1 + t)
  - kw*ln(1 + 2*t)
initial_state:
  position:
  - 0.05104190727624597
  - -0.22574389465220018
  - -0.021411527509927128
  velocity:
  - 0.4659720692021063
  - -0.10602768581075978
  - 0.45185870954370033
  attitude:
  - -0.010792578081404996
  - -0.006752349483464938
  - -0.0016404888369624254
vehicle:
  mass_scale: 0.836603968336873
  inertia_scale:
  - 1.036621510469025
  - 0.8648789417686611
  - 0.9516934182724723
  thrust_coefficient_scale: 0.9917915445894073
  moment_coefficient_scale: 0.9841849313084187
  motor_time_constant: 0.02812069064978416
odometry_noise:
  position: 0.003196936797882951
  velocity: 0.005327853011144983
  attitude: 0.0007854273963279095
  angular_velocity: 0.009582794510728502
  seed: 1186023439
faults:
- rotor: 4
  time: 5.0
  efficiency: 0.7
