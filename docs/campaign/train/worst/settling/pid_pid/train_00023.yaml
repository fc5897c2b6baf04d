name: train_00023
description: sample 23 of campaign train (seed 1701), base train/figure8
duration: 8.0
constants:
  A: 1.5
  w: 0.6
  kv: 1.1719809531935186
  fv: 1.0315699710662172
  kw: 1.0130315993294565
  fw: 0.837837223556402
  ts: 5.406897250035632
  dx: -0.03878471578641152
  dy: 0.5779900352441346
  dz: -0.4565140659235143
  sx: -0.5450928201448564
  sy: -0.10911570040183738
  sz: 0.22681983701637654
reference:
  kind: position
  position:
  - A*sin(w*t)
  - A*sin(2*w*t)/2
  - 0
  yaw: 0.6*sin(w*t)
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
  - -0.07507693495265365
  - 0.021651507862273864
  - -0.10924921863590471
  velocity:
  - -0.015105001794328783
  - 0.08530348671191698
  - -0.10618208079054477
  attitude:
  - 0.041246619862241964
  - -0.0044706576582934626
  - -0.047103521960533065
vehicle:
  mass_scale: 1.049250472023295
  inertia_scale:
  - 0.9204453524590389
  - 0.7758489378376181
  - 1.2297352294199113
  thrust_coefficient_scale: 1.013092518571654
  moment_coefficient_scale: 0.992197610904795
  motor_time_constant: 0.01752654088102421
odometry_noise:
  position: 0.0013819560457442493
  velocity: 0.0141176392085323
  attitude: 0.0033108145757092767
  angular_velocity: 0.0057125430260383326
  seed: 1230986056
faults:
- rotor: 4
  time: 5.0
  efficiency: 0.7
