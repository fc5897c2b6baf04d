name: train_00012
description: sample 12 of campaign train (seed 1701), base train/figure8
duration: 8.0
constants:
  A: 1.5
  w: 0.6
  kv: 0.9218343702419385
  fv: 0.5315362415822996
  kw: 0.8767630515899525
  fw: 1.1400036581200825
  ts: 4.995294754465556
  dx: -0.22717691393029915
  dy: -0.4561970450847451
  dz: -0.35608211635919157
  sx: 0.2544534105557168
  sy: -0.5356637108128389
  sz: -0.7591571953106911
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
  - kw*(0.2 + 0.2*sin(fw*t))
  - kw*(0.15 + 0.1*sin(fw*t))
  - kw*0.1*sin(fw*t)
initial_state:
  position:
  - 0.06241593491304175
  - 0.03451808842738938
  - -0.02414660173514728
  velocity:
  - -0.20190019903522796
  - 0.3954343154273821
  - 0.2630286683126271
  attitude:
  - 0.010528899412012911
  - -0.01597399372230927
  - 0.008159792121945297
vehicle:
  mass_scale: 0.9952333495686196
  inertia_scale:
  - 1.0115213764785498
  - 1.174015850722315
  - 1.0755068658806803
  thrust_coefficient_scale: 0.9754692973852266
  moment_coefficient_scale: 0.9972992721937717
  motor_time_constant: 0.02824053116143594
odometry_noise:
  position: 0.009366549805713144
  velocity: 0.01638243364511669
  attitude: 0.0003653504747790339
  angular_velocity: 0.0029728690401672154
  seed: 765690932
faults: []
