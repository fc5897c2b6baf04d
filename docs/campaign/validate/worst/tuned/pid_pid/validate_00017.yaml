name: validate_00017
description: sample 17 of campaign validate (seed 4242), base validate/helix_heading
duration: 10.0
constants:
  r: 2.0
  w: 0.35
  h: 0.1
  kv: 0.7891365903951224
  fv: 1.448901915278911
  kw: 0.19073280568430154
  fw: 1.113160086853276
  ts: 4.224620055412036
  dx: -0.420813706729588
  dy: 0.46108685331847876
  dz: -0.47712530964579136
  sx: 0.7719185628649461
  sy: 0.2286261823452289
  sz: -0.3758263985321939
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - h*t
  yaw: w*t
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
  - -0.0059876975573614506
  - -0.0774252324951376
  - -0.015079169761295905
  velocity:
  - -0.20947297236689857
  - 0.21402937344204276
  - -0.09142938769968917
  attitude:
  - -0.011743833625627592
  - -0.021823091241241068
  - 0.03591922217908884
vehicle:
  mass_scale: 1.1894395519211667
  inertia_scale:
  - 0.7975862299188641
  - 0.86351892681161
  - 1.2521026212938287
  thrust_coefficient_scale: 0.9590534528893124
  moment_coefficient_scale: 1.0073371901789046
odometry_noise:
  position: 0.005182594742991604
  velocity: 0.01062199006630464
  attitude: 0.0032694200562012926
  angular_velocity: 0.008611072280890794
  seed: 531432182
faults:
- rotor: 4
  time: 5.0
  efficiency: 0.7
