name: stress_00024
description: sample 24 of campaign stress (seed 9090), base stress/lemniscate_climb
duration: 10.0
constants:
  a: 1.8
  w: 0.5
  kv: 1.2898451509315365
  fv: 1.838844468577384
  kw: 1.5720235070424515
  fw: 1.274984064365999
  ts: 4.150791417991538
  dx: -0.5444707737806761
  dy: 0.5583246864936597
  dz: 0.24386990600610936
  sx: 0.07847732501042848
  sy: 1.1622974768017424
  sz: 0.4881273061782079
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
  - kw*ln(1 + t)
  - kw*ln(1 + t)
  - kw*ln(1 + 2*t)
wind:
  drag_coefficient: 0.3
  dryden:
    w20: 5.687650177112098
    airspeed: 5.0
    heading: 1.556074247302821
    seed: 2014396324
faults:
- rotor: 5
  time: 4.073153769888618
  efficiency: 0.6
initial_state:
  position:
  - 0.11026171616313948
  - 0.032151110690148754
  - -0.0025897615373539117
  velocity:
  - 0.06591750866115524
  - -0.13680032934422107
  - -0.21797804320056344
  attitude:
  - -0.06679473194997139
  - 0.020611958066494376
  - 0.05359073010579642
vehicle:
  mass_scale: 1.120277170099818
  inertia_scale:
  - 0.6572560454664312
  - 0.8820026521333254
  - 1.1814421387535738
  thrust_coefficient_scale: 1.074555970566412
  moment_coefficient_scale: 1.0104495595557603
  motor_time_constant: 0.015707145215721516
odometry_noise:
  position: 0.011022676589102465
  velocity: 0.003615334148397878
  attitude: 0.002968996606108446
  angular_velocity: 0.006239897811493068
  seed: 2091163334
