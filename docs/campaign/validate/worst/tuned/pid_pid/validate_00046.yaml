name: validate_00046
description: sample 46 of campaign validate (seed 4242), base validate/helix_heading
duration: 10.0
constants:
  r: 2.0
  w: 0.35
  h: 0.1
  kv: 0.6833534048398444
  fv: 0.574792877131364
  kw: 0.4301464372758719
  fw: 1.0121921310611623
  ts: 3.645525370748903
  dx: 0.579415306552279
  dy: 0.5085021986606956
  dz: -0.5585918610358194
  sx: 0.6765800933952268
  sy: 0.18156737826802893
  sz: -0.38816974402548077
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
  - -0.02660796610182969
  - 0.01569687525662207
  - 0.04311517206889017
  velocity:
  - 0.15587847181572606
  - 0.15954486205793192
  - 0.057860270037736854
  attitude:
  - 0.011665036971170564
  - 0.0005637352589572418
  - 0.03441139139853269
vehicle:
  mass_scale: 1.0947768609084045
  inertia_scale:
  - 1.2963963968316048
  - 1.2646320672144373
  - 0.8101577906426211
  thrust_coefficient_scale: 0.9931658918330792
  moment_coefficient_scale: 0.9811499461590028
odometry_noise:
  position: 0.00829258831237142
  velocity: 0.014305770398404884
  attitude: 0.0003031849874238957
  angular_velocity: 0.009298080580862246
  seed: 1396382276
faults: []
