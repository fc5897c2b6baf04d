name: stress_00011
description: sample 11 of campaign stress (seed 9090), base stress/lemniscate_climb
duration: 10.0
constants:
  a: 1.8
  w: 0.5
  kv: 0.6618053450875061
  fv: 1.1526775366495703
  kw: 1.497144848635005
  fw: 1.2205466954906536
  ts: 5.254050741505406
  dx: -0.24509881039433068
  dy: -0.778266541252015
  dz: -0.2752287158774628
  sx: 0.7586191053845377
  sy: 0.15085021691740597
  sz: -0.7679022475012249
reference:
  kind: position
  position:
  - a*sin(w*t)
  - 0.5*a*sin(2*w*t)
  - 0.15*t + 0.4*sin(w*t)**2
  yaw: 0.5*sin(0.4*t)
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
    w20: 7.720187895746056
    airspeed: 5.0
    heading: -1.8859955785381513
    seed: 1529934112
faults:
- rotor: 1
  time: 4.897671522651209
  efficiency: 1.0
initial_state:
  position:
  - 0.2261314607616057
  - 0.11913630979832303
  - 0.0971097719698336
  velocity:
  - -0.2854795433220239
  - -0.243753298402805
  - 0.08156690837284464
  attitude:
  - -0.00833972401091109
  - -0.16162387649235657
  - -0.033012325209287346
vehicle:
  mass_scale: 0.8819177446444773
  inertia_scale:
  - 1.2916740954467103
  - 1.0422625293467886
  - 1.2565441452898363
  thrust_coefficient_scale: 1.0370271273089016
  moment_coefficient_scale: 1.0609685092248897
  motor_time_constant: 0.03324259054479504
odometry_noise:
  position: 0.006248736041186294
  velocity: 0.01951495663268718
  attitude: 0.003623583753327907
  angular_velocity: 0.008142550304839485
  seed: 506472324
