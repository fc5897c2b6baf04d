name: stress_00171
description: sample 171 of campaign stress (seed 9090), base stress/orbit_fast
duration: 10.0
constants:
  r: 1.0
  w: 1.0
  kv: 1.5423164610347602
  fv: 1.9872519749401176
  kw: 1.4426634071365507
  fw: 1.9746275412530498
  ts: 3.174723577507153
  dx: -0.6784998561804552
  dy: 0.06646987663851989
  dz: -0.3075866639198793
  sx: 1.1671516279970662
  sy: 0.7174921163962436
  sz: -1.0060863708301477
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
  - kw*ln(1 + t)
  - kw*ln(1 + t)
  - kw*ln(1 + 2*t)
wind:
  drag_coefficient: 0.3
  dryden:
    w20: 2.1252378871399316
    airspeed: 5.0
    heading: -2.418443180504163
    seed: 1046058142
faults:
- rotor: 1
  time: 4.406871233864949
  efficiency: 0.6
initial_state:
  position:
  - 0.05451988969843356
  - 0.15133382300816553
  - 0.015766108219529302
  velocity:
  - -0.44929980060435964
  - 0.20688637737316462
  - -0.03193706899322015
  attitude:
  - 0.034907772205024945
  - -0.01881036402519304
  - 0.03240765267524075
vehicle:
  mass_scale: 1.1182709581285526
  inertia_scale:
  - 0.8117339355298748
  - 1.1022913752040673
  - 0.8575866336655326
  thrust_coefficient_scale: 0.9645899725082283
  moment_coefficient_scale: 1.0683920007173426
  motor_time_constant: 0.026491957374289943
odometry_noise:
  position: 0.008898070747136078
  velocity: 0.004208301491631161
  attitude: 0.0007675042355361445
  angular_velocity: 0.0036594503945237516
  seed: 2045697754
