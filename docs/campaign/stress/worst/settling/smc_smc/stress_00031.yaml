name: stress_00031
description: sample 31 of campaign stress (seed 9090), base stress/lemniscate_climb
duration: 10.0
constants:
  a: 1.8
  w: 0.5
  kv: 1.0216245015977843
  fv: 0.9544585543623845
  kw: 1.0426612652084217
  fw: 1.6986290167233369
  ts: 4.937456582520438
  dx: -0.7241827131886837
  dy: 0.5555116657117187
  dz: -0.425386967086391
  sx: 1.138278902284416
  sy: -0.801936028620174
  sz: -0.4095758402450824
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
    w20: 8.411804737414084
    airspeed: 5.0
    heading: 1.953745226732544
    seed: 1982634789
faults:
- rotor: 2
  time: 6.9378438975300565
  efficiency: 1.0
initial_state:
  position:
  - -0.04281462683370969
  - -0.10349057246037874
  - 0.054048678214020277
  velocity:
  - 0.27302054258655367
  - -0.2007432340160145
  - -0.18783414387799827
  attitude:
  - 0.0019929751297571947
  - -0.0033595548784208073
  - -0.062307098052540005
vehicle:
  mass_scale: 1.0017155579129617
  inertia_scale:
  - 1.088248401719619
  - 1.201333891678538
  - 1.2489788468898442
  thrust_coefficient_scale: 1.0139165043021385
  moment_coefficient_scale: 0.94957000547066
  motor_time_constant: 0.01703700779364497
odometry_noise:
  position: 0.0026796815955462934
  velocity: 0.005566631798267153
  attitude: 0.0019340507966003676
  angular_velocity: 0.008575196963405042
  seed: 626793980
