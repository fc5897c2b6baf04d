name: train_00043
description: sample 43 of campaign train (seed 1701), base train/hover_steps
duration: 8.0
constants:
  W: 0.5
  kv: 0.9399694215136843
  fv: 1.4237749522575807
  kw: 0.8578299577657602
  fw: 1.2075382915679878
  ts: 5.268948823203525
  dx: -0.43070238330629296
  dy: -0.5760795672051293
  dz: -0.2686916687366
  sx: -0.4309559666954222
  sy: -0.7273434019684712
  sz: 0.21483481673827232
reference:
  kind: position
  position:
  - 0.8*0.5*(1 + tanh((t - 3)/W))
  - -0.5*0.5*(1 + tanh((t - 5)/W))
  - 0.5*0.5*(1 + tanh((t - 4)/W))
  yaw: 0.5*0.5*(1 + tanh((t - 5.5)/W))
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
  - 0.08559623958087605
  - 0.006687277013055578
  - -0.007582602671430652
  velocity:
  - 0.37756590790508604
  - 0.06197305737428728
  - 0.2751848534509399
  attitude:
  - 0.03020577552300528
  - -0.002412959143852904
  - -0.019651563489552406
vehicle:
  mass_scale: 0.9662420109477317
  inertia_scale:
  - 1.134732937555087
  - 1.0995687241640617
  - 0.9556064249157532
  thrust_coefficient_scale: 1.013480278430483
  moment_coefficient_scale: 1.044959020447971
  motor_time_constant: 0.008135974015356992
odometry_noise:
  position: 0.003885585002482459
  velocity: 0.01984776778563856
  attitude: 0.0023763905753638338
  angular_velocity: 0.0020168882919540643
  seed: 1847505670
faults: []
