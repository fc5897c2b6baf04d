name: stress_00078
description: sample 78 of campaign stress (seed 9090), base stress/spiral_descent
duration: 10.0
constants:
  w: 0.6
  kv: 1.2604773593402019
  fv: 1.7556494522982287
  kw: 1.4338995069507903
  fw: 1.7219508440057005
  ts: 5.156987724826167
  dx: -0.32011533044366447
  dy: -0.12894271509480149
  dz: 0.30440437342349
  sx: 0.3169907266610319
  sy: 0.26196403631024334
  sz: -1.012857248351821
reference:
  kind: position
  position:
  - (0.5 + 0.1*t)*sin(w*t)
  - (0.5 + 0.1*t)*(1 - cos(w*t))
  - 2 - 0.2*t
  yaw: 0.25*t
initial_state:
  position:
  - -0.20555854651362365
  - -0.029417212615029924
  - -0.01540643266293232
  velocity:
  - 0.020842695330171256
  - 0.16147984478431726
  - 0.025819169695041912
  attitude:
  - -0.007913569039252737
  - 0.0063733949540928985
  - -0.030420140347228744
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
    w20: 3.7750220499707976
    airspeed: 5.0
    heading: 1.4028779406713503
    seed: 29879235
faults:
- rotor: 6
  time: 3.670677237670657
  efficiency: 0.7
vehicle:
  mass_scale: 0.7750609066043775
  inertia_scale:
  - 1.1685767732467367
  - 1.046476799378548
  - 0.9160547816687092
  thrust_coefficient_scale: 0.9449336112138291
  moment_coefficient_scale: 1.076688092309458
  motor_time_constant: 0.02833257577934538
odometry_noise:
  position: 0.005766698962226646
  velocity: 0.0008840035378131884
  attitude: 0.0036226576563170763
  angular_velocity: 0.002340120735728707
  seed: 1310004502
