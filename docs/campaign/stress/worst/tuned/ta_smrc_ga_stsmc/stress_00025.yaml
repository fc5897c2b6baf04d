name: stress_00025
description: sample 25 of campaign stress (seed 9090), base stress/lemniscate_climb
duration: 10.0
constants:
  a: 1.8
  w: 0.5
  kv: 1.1515118523771601
  fv: 1.304431665771799
  kw: 0.9689025770030177
  fw: 1.591216890813306
  ts: 4.734837179535498
  dx: 0.5396192943550067
  dy: -0.7250513491324373
  dz: 0.7369717086213647
  sx: -0.5199522340788416
  sy: -0.12324474783746764
  sz: -1.093046259068923
reference:
  kind: position
  position:
  - a*sin(w*t)
  - 0.5*a*sin(2*w*t)
  - 0.15*t + 0.4*sin(w*t)**2
  yaw: 0.5*sin(0.4*t)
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
wind:
  drag_coefficient: 0.3
  dryden:
    w20: 9.15065433661906
    airspeed: 5.0
    heading: 3.103760900479483
    seed: 1458899873
faults:
- rotor: 2
  time: 4.0137477757079285
  efficiency: 1.0
initial_state:
  position:
  - -0.17066336059146867
  - 0.3045204983850327
  - 0.08018505939445918
  velocity:
  - -0.5851883860787904
  - -0.015683602142244204
  - -0.035532368472597546
  attitude:
  - -0.01974960100840945
  - 0.01129076310847182
  - -0.05327971784340252
vehicle:
  mass_scale: 1.3314838688155863
  inertia_scale:
  - 0.8717656230420783
  - 1.27840578062474
  - 1.0381255696141953
  thrust_coefficient_scale: 0.9206111401862938
  moment_coefficient_scale: 0.9482514570581984
  motor_time_constant: 0.01743297190591521
odometry_noise:
  position: 0.006192743894332095
  velocity: 0.0030965763611216337
  attitude: 0.0004574603903207676
  angular_velocity: 0.0009135040972962472
  seed: 927180335
