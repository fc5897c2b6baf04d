# Settling check beyond the paper (docs/scenarios.md): a level circle, r = 1 m at 1 rad/s,
# so the roll/pitch setpoint is a 5.7 deg tilt turning at a constant 1 rad/s; 40 s, no noise.
# It starts at the origin moving at 1 m/s while the vehicle is at rest.
name: circle
description: 'Level circle r = 1 m at 1 rad/s: a 5.7 deg tilt turning at 1 rad/s, 40 s.'
duration: 40.0
constants: {r: 1.0, w: 1.0}
reference:
  kind: position
  position: [r*sin(w*t), r*(1 - cos(w*t)), 0]
  yaw: 0
metrics:
  transient: 10.0
