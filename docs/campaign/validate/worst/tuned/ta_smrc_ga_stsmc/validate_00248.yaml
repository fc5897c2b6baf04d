name: validate_00248
description: sample 248 of campaign validate (seed 4242), base validate/circle_yaw
duration: 10.0
constants:
  r: 1.2
  w: 0.8
  kv: 0.8040605958841366
  fv: 0.9414316249485196
  kw: 0.7537447058851886
  fw: 0.9684424873963007
  ts: 4.983131283398409
  dx: -0.5993185963594984
  dy: -0.42367285963188783
  dz: 0.22453621153989067
  sx: 0.25354041738489785
  sy: -0.6494673925068778
  sz: 0.24018334604593683
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - 0
  yaw: 0.7*sin(0.6*t)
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
  - -0.22853742949815872
  - 0.03949985661885952
  - 0.12984136650130526
  velocity:
  - 0.1213158961054745
  - 0.3686712255026656
  - 0.06544499202875534
  attitude:
  - 0.01758303495064205
  - -0.05015480000447888
  - 0.0009373861310609682
vehicle:
  mass_scale: 1.0273351142324108
  inertia_scale:
  - 1.1509302048889014
  - 0.9263840175362023
  - 0.7131313790364125
  thrust_coefficient_scale: 1.0070403947967783
  moment_coefficient_scale: 1.0306376781637563
odometry_noise:
  position: 0.009764804054256174
  velocity: 0.014210907977768718
  attitude: 0.0009734322130041847
  angular_velocity: 0.0020467814286874355
  seed: 1415697504
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
