name: helix_uncertainty_00368
description: sample 368 of campaign helix_uncertainty (seed 2025)
duration: 10.0
constants:
  r: 1.0
  w: 0.5
  h: 0.2
  kv: 1.1889114194994466
  kw: 0.2614663264372712
  fv: 1.3238362764074574
  fw: 1.4647751253635877
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - h*t
  yaw: 0
disturbance:
  acceleration:
  - kv*0.5*sin(fv*0.5*t)
  - kv*0.5*cos(fv*0.3*t + pi/4)
  - kv*0.2
  angular_acceleration:
  - kw*(0.2 + 0.2*sin(fw*t))
  - kw*(0.15 + 0.1*sin(fw*t))
  - kw*0.1*sin(fw*t)
metrics:
  transient: 2.0
wind:
  drag_coefficient: 0.2
  velocity:
  - 0.026918067932272385
  - 0.006230337481369546
  - 0.24337264865765035
vehicle:
  mass_scale: 0.8945135675723468
  inertia_scale:
  - 0.9591856587460261
  - 1.2416794599434546
  - 0.9165866719193628
  thrust_coefficient_scale: 1.062047467561821
  moment_coefficient_scale: 1.0563183719684357
  arm_length_scale: 1.0024763838487338
odometry_noise:
  position: 0.002842966402233576
  velocity: 0.003944118982798829
  attitude: 0.000386139147976273
  angular_velocity: 0.0078531423668842
  seed: 481849676
faults:
- rotor: 1
  time: 5.0
  efficiency: 0.5
initial_state:
  position:
  - 0.11321324318786177
  - -0.027184311077710722
  - -0.08409710518954779
  attitude:
  - 0.017560045542612115
  - -0.0021320731464237507
  - 0.028635522082947104
