name: validate_00210
description: sample 210 of campaign validate (seed 4242), base validate/hover_steps
duration: 10.0
constants:
  W: 0.5
  kv: 0.36628007035384835
  fv: 0.7726354357905044
  kw: 1.1322086773592621
  fw: 0.8071410043124762
  ts: 3.886135200558121
  dx: 0.4325100141352568
  dy: -0.23607310669089548
  dz: 0.24143535815245354
  sx: -0.6870754833875016
  sy: 0.5438830289579919
  sz: -0.16157766246635263
reference:
  kind: position
  position:
  - -0.5*0.5*(1 + tanh((t - 4.5)/W))
  - 0.6*0.5*(1 + tanh((t - 3)/W))
  - -0.4*0.5*(1 + tanh((t - 7)/W))
  yaw: 0.8*0.5*(1 + tanh((t - 5.5)/W))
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
  - -0.09826244976051418
  - -0.16784998544813004
  - -0.18290881382381202
  velocity:
  - -0.2398568661415138
  - -0.20977408541787956
  - 0.06683484562916465
  attitude:
  - 0.011290747845401256
  - -0.037146497474371196
  - 0.02916747822245542
vehicle:
  mass_scale: 0.9216769057799118
  inertia_scale:
  - 0.9263672333902577
  - 0.9189169655143539
  - 1.278454873905402
  thrust_coefficient_scale: 1.0077308370864837
  moment_coefficient_scale: 0.9588686366843274
odometry_noise:
  position: 0.007787621665406272
  velocity: 0.0025055439223720223
  attitude: 0.002406039733154768
  angular_velocity: 0.008576833242997458
  seed: 622303526
faults:
- rotor: 4
  time: 5.0
  efficiency: 0.7
