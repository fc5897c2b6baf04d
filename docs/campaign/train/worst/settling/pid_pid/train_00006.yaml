name: train_00006
description: sample 6 of campaign train (seed 1701), base train/helix_fast
duration: 8.0
constants:
  r: 1.5
  w: 0.7
  h: 0.3
  kv: 0.960720544916529
  fv: 1.4236501934797707
  kw: 0.25430312676047556
  fw: 0.6507560961394389
  ts: 3.504478667006709
  dx: -0.061457752903880225
  dy: 0.47083052595766073
  dz: -0.4986888986525505
  sx: -0.22681920765595487
  sy: 0.44862038317783104
  sz: 0.20714735992061883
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
  - 0.19488809489845949
  - 0.007459240775371101
  - -0.061206229354947864
  velocity:
  - -0.14343336903405632
  - 0.007284572517113568
  - 0.12330134257562525
  attitude:
  - -0.012524799465583132
  - 0.0069837132173149
  - 0.03149765334700566
vehicle:
  mass_scale: 1.1094924251391567
  inertia_scale:
  - 0.7003685825669349
  - 0.8920590515785536
  - 1.2687276623324883
  thrust_coefficient_scale: 1.0408980827394674
  moment_coefficient_scale: 0.9569276523448669
  motor_time_constant: 0.023113066285694685
odometry_noise:
  position: 0.008663881197753269
  velocity: 0.007257891658368598
  attitude: 0.001914839224010316
  angular_velocity: 0.008470172326481666
  seed: 1575195011
faults:
- rotor: 4
  time: 5.0
  efficiency: 0.7
