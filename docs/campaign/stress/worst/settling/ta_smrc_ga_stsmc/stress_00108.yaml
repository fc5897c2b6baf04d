name: stress_00108
description: sample 108 of campaign stress (seed 9090), base stress/dash_and_stop
duration: 10.0
constants:
  W: 0.6
  kv: 0.8008435278519692
  fv: 0.550287756789513
  kw: 1.562821270841564
  fw: 0.6329571118474948
  ts: 6.3783285342218985
  dx: -0.6729227946498002
  dy: 0.6778590789607453
  dz: 0.32704874645406523
  sx: -1.161957020032818
  sy: 0.7473295442374348
  sz: 0.4691298411025988
reference:
  kind: position
  position:
  - 1.5*0.5*(1 + tanh((t - 3)/W)) - 1.5*0.5*(1 + tanh((t - 7)/W))
  - 0.5*(1 + tanh((t - 4.5)/W))
  - 0
  yaw: 1.2*0.5*(1 + tanh((t - 5)/W))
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
    w20: 6.377935617143833
    airspeed: 5.0
    heading: 0.03424102218957481
    seed: 1243514908
faults:
- rotor: 6
  time: 3.536898931157436
  efficiency: 1.0
initial_state:
  position:
  - -0.06388587626663379
  - -0.1657082229865014
  - 0.049359025677907245
  velocity:
  - -0.5385109544514265
  - 0.00048410132476676694
  - -0.07755007823093321
  attitude:
  - -0.0546889569175317
  - 0.02040521436389473
  - 0.01839679525386642
vehicle:
  mass_scale: 0.9224177215931257
  inertia_scale:
  - 1.3399243719360738
  - 0.7482355458104719
  - 1.2358202447155642
  thrust_coefficient_scale: 1.0566964609081893
  moment_coefficient_scale: 0.9950940761168691
  motor_time_constant: 0.02291841530643344
odometry_noise:
  position: 0.004597867215118763
  velocity: 0.024717601631527454
  attitude: 0.0003961192860460289
  angular_velocity: 0.00746616925199444
  seed: 728215462
