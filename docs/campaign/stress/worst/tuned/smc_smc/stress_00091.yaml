name: stress_00091
description: sample 91 of campaign stress (seed 9090), base stress/spiral_descent
duration: 10.0
constants:
  w: 0.6
  kv: 1.5434390137998542
  fv: 0.6220934688389439
  kw: 1.5428177048953837
  fw: 1.613118445028008
  ts: 6.410080669135061
  dx: 0.2703823937388843
  dy: 0.72168302110117
  dz: -0.5227177339182183
  sx: -0.19470742659498175
  sy: 0.8079339590073691
  sz: -0.9791171017396587
reference:
  kind: position
  position:
  - (0.5 + 0.1*t)*sin(w*t)
  - (0.5 + 0.1*t)*(1 - cos(w*t))
  - 2 - 0.2*t
  yaw: 0.25*t
initial_state:
  position:
  - 0.19497635451620385
  - 0.08778447109762307
  - -0.0722680791138921
  velocity:
  - -0.33823753268234785
  - 0.13383575451016552
  - 0.0998540102010242
  attitude:
  - 0.040027340457389905
  - -0.034057721080939025
  - -0.021109415362730505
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
wind:
  drag_coefficient: 0.3
  dryden:
    w20: 6.8932889674429845
    airspeed: 5.0
    heading: -1.4125789935875013
    seed: 1144459685
faults:
- rotor: 2
  time: 4.985209136213996
  efficiency: 1.0
vehicle:
  mass_scale: 1.01606620506977
  inertia_scale:
  - 1.2961831882285204
  - 1.1223004977927593
  - 1.271431800810442
  thrust_coefficient_scale: 1.0266697824964977
  moment_coefficient_scale: 0.9899006145681867
  motor_time_constant: 0.02083448016142693
odometry_noise:
  position: 0.012424184789652199
  velocity: 0.0001213512587316945
  attitude: 0.0006380347825844014
  angular_velocity: 0.005299548203031371
  seed: 1363763257
