name: stress_00057
description: sample 57 of campaign stress (seed 9090), base stress/spiral_descent
duration: 10.0
constants:
  w: 0.6
  kv: 0.8010887806964122
  fv: 1.0679806115149517
  kw: 0.5769029994864247
  fw: 0.8234445286382434
  ts: 4.959685237037448
  dx: -0.2893521285691225
  dy: 0.39594539604468104
  dz: -0.20614927077029255
  sx: -1.114384557378836
  sy: -0.5821716648883982
  sz: -0.9958095961159339
reference:
  kind: position
  position:
  - (0.5 + 0.1*t)*sin(w*t)
  - (0.5 + 0.1*t)*(1 - cos(w*t))
  - 2 - 0.2*t
  yaw: 0.25*t
initial_state:
  position:
  - 0.027371430867415628
  - 0.06200119815896559
  - -0.2794699343760199
  velocity:
  - -0.1449359722403406
  - -0.12851214710684944
  - -0.5603855436676958
  attitude:
  - 0.07432505757491126
  - -0.01964428327341553
  - 0.020567154341597484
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
    w20: 8.5216218010757
    airspeed: 5.0
    heading: -1.2109963900649154
    seed: 1107754174
faults:
- rotor: 6
  time: 5.175591669669645
  efficiency: 0.8
vehicle:
  mass_scale: 1.1542766417185402
  inertia_scale:
  - 0.6559426109326272
  - 0.9375482732547671
  - 0.8248689217070088
  thrust_coefficient_scale: 1.0169701446248829
  moment_coefficient_scale: 0.937592483997423
  motor_time_constant: 0.03225491268244956
odometry_noise:
  position: 0.003609308684374635
  velocity: 0.020128746893454553
  attitude: 0.002548416491095349
  angular_velocity: 0.005147235045606109
  seed: 457158024
