name: validate_00120
description: sample 120 of campaign validate (seed 4242), base validate/climb_descend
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
  kv: 0.4861322368381125
  fv: 0.657936494270296
  kw: 1.1503442988421049
  fw: 1.1464906524054852
  ts: 3.6525360289254247
  dx: 0.26675568003063954
  dy: -0.3673491586831347
  dz: -0.3060096806927224
  sx: -0.7674099682507342
  sy: -0.31688165915085786
  sz: 0.5903472236352441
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
  - 0.05255934776701663
  - -0.06542999689858119
  - 0.014366302489470057
  velocity:
  - -0.12444212095536805
  - 0.23034098514381374
  - 0.16332229314667054
  attitude:
  - 0.0737046949425378
  - 0.014621958799959155
  - 0.04269118234676762
vehicle:
  mass_scale: 0.8465022994557357
  inertia_scale:
  - 1.1541494567017838
  - 1.0010497897754629
  - 1.0313864934145758
  thrust_coefficient_scale: 1.0126613893688956
  moment_coefficient_scale: 0.9915928899782797
odometry_noise:
  position: 0.00986558991588074
  velocity: 0.014033635252449017
  attitude: 0.0024487022224029325
  angular_velocity: 0.00707822097288243
  seed: 542097618
faults: []
