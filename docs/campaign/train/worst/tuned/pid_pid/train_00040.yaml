name: train_00040
description: sample 40 of campaign train (seed 1701), base train/hover_steps
duration: 8.0
constants:
  W: 0.5
  kv: 0.4099049194971125
  fv: 0.902932224980154
  kw: 0.038506261264128656
  fw: 1.1763866402152912
  ts: 4.6957945398555925
  dx: -0.2764511615058231
  dy: 0.5671352331314078
  dz: -0.17154066787797656
  sx: -0.005159088018040103
  sy: -0.7871299856096501
  sz: 0.1756128843746032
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
  - kw*(0.2 + 0.2*sin(fw*t))
  - kw*(0.15 + 0.1*sin(fw*t))
  - kw*0.1*sin(fw*t)
initial_state:
  position:
  - 0.003597980835891272
  - -0.07906659825528677
  - 0.049803512836575
  velocity:
  - -0.035000560775367076
  - -0.08002154095400475
  - -0.09415880824559197
  attitude:
  - 0.017307638572736938
  - 0.02897747545255136
  - -0.010459135233473948
vehicle:
  mass_scale: 1.1395231552336313
  inertia_scale:
  - 1.2270223506689906
  - 1.1183247294106162
  - 0.7251551267999814
  thrust_coefficient_scale: 0.995401379994178
  moment_coefficient_scale: 1.0190658147629923
  motor_time_constant: 0.018619374957229755
odometry_noise:
  position: 0.003945458437306476
  velocity: 0.0056833258973602455
  attitude: 0.001714473217773647
  angular_velocity: 0.00452300432082846
  seed: 1850069872
faults: []
