name: train_00026
description: sample 26 of campaign train (seed 1701), base train/climb_yaw
duration: 8.0
constants:
  vz: 0.6
  wy: 0.4
  kv: 0.3066996866387775
  fv: 1.1131472266006774
  kw: 0.7877808583400018
  fw: 1.2338901818976091
  ts: 3.6857967019400215
  dx: -0.11427667412788317
  dy: -0.5982344187176213
  dz: -0.22509909121888266
  sx: 0.5211782041554716
  sy: -0.24090143577308332
  sz: 0.6619951033157017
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
  - 0.1564339815313862
  - 0.015627572554147984
  - -0.12409595012696979
  velocity:
  - -0.30341813349374436
  - 0.11991215719697118
  - 0.44187957378431797
  attitude:
  - 0.009206681510507492
  - -0.0409436431793353
  - 0.0546664628958158
vehicle:
  mass_scale: 0.9918223762125163
  inertia_scale:
  - 1.1494375497450986
  - 0.7488290878311865
  - 0.9827962569570301
  thrust_coefficient_scale: 0.9903199946031235
  moment_coefficient_scale: 1.0243457611638684
  motor_time_constant: 0.012193916295343369
odometry_noise:
  position: 0.00034895158626359167
  velocity: 0.010278681434416183
  attitude: 0.0010892998292363354
  angular_velocity: 0.005524923030307887
  seed: 737889649
faults:
- rotor: 4
  time: 5.0
  efficiency: 0.7
