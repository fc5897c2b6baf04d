name: validate_00003
description: sample 3 of campaign validate (seed 4242), base validate/helix_heading
duration: 10.0
constants:
  r: 2.0
  w: 0.35
  h: 0.1
  kv: 0.5116964312759088
  fv: 1.006723810670234
  kw: 0.8781603649898703
  fw: 0.6797377177197017
  ts: 5.121712737868566
  dx: 0.35895707860091763
  dy: -0.5160953749608234
  dz: 0.21946123975023546
  sx: -0.5466015129388577
  sy: -0.7598274740547144
  sz: 0.30918626140472716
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
  - 0.049896323383523865
  - -0.021921248730480618
  - 0.03129886200476103
  velocity:
  - -0.25768183710575054
  - 0.17869837087954013
  - -0.26764801894953477
  attitude:
  - -0.018218785110902518
  - 0.027592704435621025
  - 0.015644566347628674
vehicle:
  mass_scale: 1.0825924240507945
  inertia_scale:
  - 0.7750529539115427
  - 1.108792412713507
  - 1.0036291383293476
  thrust_coefficient_scale: 0.9902046140455878
  moment_coefficient_scale: 0.9800225022631901
odometry_noise:
  position: 0.0034843398233870538
  velocity: 0.015077788509324933
  attitude: 0.0015851704599468349
  angular_velocity: 0.005136778287919642
  seed: 1529413592
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
