name: validate_00105
description: sample 105 of campaign validate (seed 4242), base validate/figure8_vertical
duration: 10.0
constants:
  A: 2.0
  w: 0.4
  kv: 0.5133199563347807
  fv: 1.3790041655990866
  kw: 0.722350897220155
  fw: 0.96576807866872
  ts: 5.762603213009475
  dx: 0.05284226866292119
  dy: -0.42614286736990586
  dz: 0.31211824470874727
  sx: -0.48792998449744335
  sy: -0.5120893862906339
  sz: -0.41441658822173744
reference:
  kind: position
  position:
  - A*sin(w*t)
  - 0
  - A*sin(2*w*t)/4
  yaw: 0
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
  - -0.07989459746651095
  - -0.049586137275854286
  - -0.07426143280072488
  velocity:
  - -0.3164798462557453
  - 0.1875760946322187
  - -0.14593109309897465
  attitude:
  - 0.05215804309173483
  - 0.030263691200918943
  - 0.06308600287951947
vehicle:
  mass_scale: 1.1656266742378663
  inertia_scale:
  - 0.8579656803604541
  - 0.9323813371289822
  - 1.1541652739237946
  thrust_coefficient_scale: 1.0460776188325092
  moment_coefficient_scale: 1.0117687892872231
odometry_noise:
  position: 0.006023853069429106
  velocity: 0.01523108232194419
  attitude: 0.003214802329525043
  angular_velocity: 0.005472386457328619
  seed: 2023952881
faults: []
