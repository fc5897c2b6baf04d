name: train_00028
description: sample 28 of campaign train (seed 1701), base train/climb_yaw
duration: 8.0
constants:
  vz: 0.6
  wy: 0.4
  kv: 1.188639413116736
  fv: 1.0507841340407107
  kw: 0.27706549971523603
  fw: 0.6050942725913184
  ts: 3.9253822755310166
  dx: -0.39560083260731294
  dy: -0.5927213845370571
  dz: -0.24671695723651416
  sx: -0.03842862029279015
  sy: -0.5336551119749797
  sz: 0.6747140883041491
reference:
  kind: position
  position:
  - 0.5*(1 - cos(0.5*t))
  - 0
  - vz*t
  yaw: wy*t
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
  - -0.020348124948211515
  - -0.04562764142989906
  - -0.12395804211413478
  velocity:
  - 0.4314049739686371
  - -0.18906978987908438
  - 0.1470474377747801
  attitude:
  - 0.032663732860824135
  - 0.009320533041010347
  - -0.006896959478042648
vehicle:
  mass_scale: 1.0048939840596531
  inertia_scale:
  - 1.158030319162859
  - 1.2618068292803957
  - 0.7641231651887022
  thrust_coefficient_scale: 1.029557770293289
  moment_coefficient_scale: 1.0146294886725298
  motor_time_constant: 0.024193220370436714
odometry_noise:
  position: 0.005487018686824752
  velocity: 0.010205238382708703
  attitude: 0.0026895831382142644
  angular_velocity: 0.007186951586758274
  seed: 1190898646
faults: []
