name: train_00004
description: sample 4 of campaign train (seed 1701), base train/helix_fast
duration: 8.0
constants:
  r: 1.5
  w: 0.7
  h: 0.3
  kv: 0.182910443668191
  fv: 1.1293219804249017
  kw: 0.42102187936539504
  fw: 1.2849824754359567
  ts: 3.1941442604890855
  dx: 0.11373044221712003
  dy: 0.24384100929006958
  dz: 0.5594997962014315
  sx: 0.05487963536331453
  sy: 0.3015369160456005
  sz: -0.7684349485237663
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
  - -0.1121382562346352
  - 0.15857373199109984
  - 0.14927194219920342
  velocity:
  - 0.11372821479831736
  - 0.2909327119185826
  - -0.07522169671979423
  attitude:
  - 0.012949474694868525
  - 0.061043838662764874
  - -0.0018458400180288838
vehicle:
  mass_scale: 0.8786911919660945
  inertia_scale:
  - 0.8142242268453401
  - 1.173566420351705
  - 0.8605572263958068
  thrust_coefficient_scale: 1.035002426831597
  moment_coefficient_scale: 1.0313193920213748
  motor_time_constant: 0.02396338197480308
odometry_noise:
  position: 0.0017037929562616371
  velocity: 0.0019989893023700423
  attitude: 0.0002898526066687893
  angular_velocity: 0.006590297605548269
  seed: 43274430
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
