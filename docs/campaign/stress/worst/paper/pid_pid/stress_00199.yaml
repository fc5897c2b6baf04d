name: stress_00199
description: sample 199 of campaign stress (seed 9090), base stress/orbit_fast
duration: 10.0
constants:
  r: 1.0
  w: 1.0
  kv: 1.2449290453593955
  fv: 1.1395421474987337
  kw: 1.1026127885413033
  fw: 1.3512562895945759
  ts: 3.82303034866469
  dx: 0.3396729124708504
  dy: -0.5999063243496434
  dz: -0.13010296049508274
  sx: -0.8735199239223459
  sy: -0.6695444785158962
  sz: 0.33712949097310263
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - 0.5*(1 - cos(0.5*t))
  yaw: w*t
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
wind:
  drag_coefficient: 0.3
  dryden:
    w20: 6.97614714473829
    airspeed: 5.0
    heading: -2.121646297666392
    seed: 1887699556
faults:
- rotor: 4
  time: 6.583701008892823
  efficiency: 0.6
initial_state:
  position:
  - 0.0702187162521967
  - 0.2167949304708931
  - 0.17997039497005468
  velocity:
  - 0.16287141793420282
  - -0.17921102438536338
  - -0.03508274584987467
  attitude:
  - -0.011312622352075436
  - 0.06677451146902336
  - 0.049068486694703324
vehicle:
  mass_scale: 1.192111858133174
  inertia_scale:
  - 1.0237804517688243
  - 1.2950815137924085
  - 1.2990070815062489
  thrust_coefficient_scale: 0.954855740198103
  moment_coefficient_scale: 1.0639592635526134
  motor_time_constant: 0.011325078760574042
odometry_noise:
  position: 0.004003809563023822
  velocity: 0.005201789329278676
  attitude: 0.003907883463076841
  angular_velocity: 0.005598068469447089
  seed: 952657643
