name: train_00018
description: sample 18 of campaign train (seed 1701), base train/figure8
duration: 8.0
constants:
  A: 1.5
  w: 0.6
  kv: 1.1878859026825295
  fv: 0.8734857818453556
  kw: 0.7020199076096122
  fw: 1.0211537051061594
  ts: 3.409806695185366
  dx: -0.43525626950712903
  dy: -0.5708644937262194
  dz: 0.5049597491343071
  sx: -0.007035240500550599
  sy: -0.28172949331146013
  sz: -0.5986528455448878
reference:
  kind: position
  position:
  - A*sin(w*t)
  - A*sin(2*w*t)/2
  - 0
  yaw: 0.6*sin(w*t)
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
  - -0.13977947726012505
  - 0.04744835807745966
  - -0.12561678080707495
  velocity:
  - -0.1723517809450414
  - -0.07731279000651334
  - 0.3494959021351938
  attitude:
  - -0.0008321728878115983
  - 0.0013099102352749658
  - 0.024730560133394187
vehicle:
  mass_scale: 1.0410252015882744
  inertia_scale:
  - 0.7489844237694623
  - 0.9184375335427577
  - 1.1258756400129672
  thrust_coefficient_scale: 1.0413619367036218
  moment_coefficient_scale: 1.0372365858729549
  motor_time_constant: 0.0026036521615035967
odometry_noise:
  position: 0.008107896377683768
  velocity: 0.015757586135631003
  attitude: 0.0006084665510070343
  angular_velocity: 0.008766134204462938
  seed: 1554656202
faults: []
