name: train_00034
description: sample 34 of campaign train (seed 1701), base train/climb_yaw
duration: 8.0
constants:
  vz: 0.6
  wy: 0.4
  kv: 1.134250282446738
  fv: 1.2737003482463238
  kw: 0.9476990653032178
  fw: 1.3294446879684672
  ts: 5.231779044559012
  dx: 0.579387825237392
  dy: -0.20290083263128994
  dz: 0.11471092281622741
  sx: -0.2917719794647692
  sy: -0.2688418967815356
  sz: 0.09225548563982444
reference:
  kind: position
  position:
  - 0.5*(1 - cos(0.5*t))
  - 0
  - vz*t
  yaw: wy*t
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
  - 0.07137736685603556
  - 0.02260991774099018
  - 0.16601564467809138
  velocity:
  - -0.2958747478439831
  - 0.021910472908918847
  - -0.42176744268745275
  attitude:
  - -0.02515616576766291
  - 0.025652762865880543
  - 0.031259166219743256
vehicle:
  mass_scale: 1.1898132762672184
  inertia_scale:
  - 0.9152138596502792
  - 0.9767467658994011
  - 1.0752671549978674
  thrust_coefficient_scale: 1.0197017519949612
  moment_coefficient_scale: 0.9513793813636517
  motor_time_constant: 0.007630127543389522
odometry_noise:
  position: 0.003928985292417593
  velocity: 0.016591851046688387
  attitude: 0.00079914428030395
  angular_velocity: 0.000385099098066658
  seed: 641132272
faults: []
