# Saturation check beyond the paper (docs/scenarios.md): a figure-eight whose reference
# starts at the origin moving at 1.27 m/s ([0.9, 0.9, 0] m/s) while the vehicle is at rest,
# so the position law starts with a large velocity error and the tilt limit clips.
name: figure8_start_mismatch
description: 'Figure-eight 1.5 m x 0.75 m at 0.6 rad/s, starting at 1.27 m/s with the vehicle at rest; 12 s.'
duration: 12.0
constants: {a: 1.5, b: 0.75, w: 0.6}
reference:
  kind: position
  position: [a*sin(w*t), b*sin(2*w*t), 0]
  yaw: 0
metrics:
  transient: 4.0
