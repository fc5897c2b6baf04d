name: validate_00045
description: sample 45 of campaign validate (seed 4242), base validate/helix_heading
duration: 10.0
constants:
  r: 2.0
  w: 0.35
  h: 0.1
  kv: 0.13115278600754787
  fv: 0.5900602688193249
  kw: 1.18112617993929
  fw: 1.4145518942815594
  ts: 3.78953292133678
  dx: 0.4112993736395455
  dy: 0.4888707334185872
  dz: 0.46495698717987877
  sx: -0.30285388213454834
  sy: -0.5894351724815448
  sz: -0.7138396377142722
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
  - kw*ln(1 + t)
  - kw*ln(1 + t)
  - kw*ln(1 + 2*t)
initial_state:
  position:
  - -0.0034056124060847758
  - -0.030880534268937495
  - 0.03565750991632871
  velocity:
  - -0.1893545691047448
  - 0.06081844070305867
  - -0.004788687985224447
  attitude:
  - 0.022902859731111606
  - -0.0039060342921700456
  - 0.016676521692324565
vehicle:
  mass_scale: 1.0880686542944291
  inertia_scale:
  - 0.7057919143992906
  - 0.8871491558682195
  - 1.095435422753173
  thrust_coefficient_scale: 1.014480299581183
  moment_coefficient_scale: 1.034711079379202
odometry_noise:
  position: 0.0048718513108348864
  velocity: 0.01453807302933276
  attitude: 0.001370941922455416
  angular_velocity: 8.114159248616026e-05
  seed: 1339692162
faults: []
