name: validate_00154
description: sample 154 of campaign validate (seed 4242), base validate/climb_descend
duration: 10.0
reference:
  kind: position
  position:
  - 0.4*t
  - 0
  - 1.5*(1 - cos(0.5*t))
  yaw: -0.3*t
metrics:
  transient: 2.0
constants:
  kv: 0.8983139345002706
  fv: 1.0772248081783204
  kw: 0.45655589530054974
  fw: 1.2086372294404177
  ts: 5.639865398406485
  dx: 0.47101723906018533
  dy: 0.23178161260348762
  dz: -0.012373238563815447
  sx: 0.03782370995417195
  sy: -0.07138601362353181
  sz: 0.05961699541912113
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
  - 0.09493593191351336
  - -0.12158736580699832
  - -0.058963066046927075
  velocity:
  - -0.11511122844205618
  - 0.07012250134312828
  - 0.16896127790986323
  attitude:
  - -0.040708218432508214
  - -0.02773911615526525
  - -0.02058080593038808
vehicle:
  mass_scale: 1.0885880800652137
  inertia_scale:
  - 0.9417988279519995
  - 1.1291894063769532
  - 1.2523715570777556
  thrust_coefficient_scale: 0.9545327414069061
  moment_coefficient_scale: 0.9617729183332431
odometry_noise:
  position: 0.0008653651855117906
  velocity: 0.01855347035042045
  attitude: 0.0018190378468237107
  angular_velocity: 0.007034846566193299
  seed: 38689331
faults:
- rotor: 1
  time: 4.0
  efficiency: 0.6
