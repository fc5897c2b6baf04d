name: train_00051
description: sample 51 of campaign train (seed 1701), base train/hover_yaw
duration: 8.0
constants:
  W: 0.5
  kv: 1.083940127564099
  fv: 1.310249417471061
  kw: 0.4959626829036772
  fw: 1.3509956335151059
  ts: 3.2250905166018216
  dx: -0.2774745806957113
  dy: 0.5185329415066012
  dz: -0.14570533952589548
  sx: 0.0259521533432171
  sy: -0.722840256228505
  sz: 0.791706862413915
reference:
  kind: position
  position:
  - 0.5*0.5*(1 + tanh((t - 4)/W))
  - 0.5*0.5*(1 + tanh((t - 4)/W))
  - 0
  yaw: 0.5*(1 + tanh((t - 2.5)/W)) - 0.5*(1 + tanh((t - 6)/W))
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
  - -0.09905530730254658
  - 0.013184765528397122
  - 0.040658387294596754
  velocity:
  - -0.2626570579125245
  - -0.0611220017927242
  - -0.279134840534041
  attitude:
  - 0.01794238608357127
  - -0.028737568865158575
  - -0.006992835841189396
vehicle:
  mass_scale: 0.8167021620385795
  inertia_scale:
  - 0.8984297723222168
  - 0.8559678932732514
  - 0.9758156348288902
  thrust_coefficient_scale: 1.0200276085733524
  moment_coefficient_scale: 0.9963979477212158
  motor_time_constant: 0.008649889164261619
odometry_noise:
  position: 0.009671869885498105
  velocity: 0.001981688775267252
  attitude: 0.0014356785046172257
  angular_velocity: 0.008678616913294362
  seed: 1789590726
faults:
- rotor: 4
  time: 5.0
  efficiency: 0.7
