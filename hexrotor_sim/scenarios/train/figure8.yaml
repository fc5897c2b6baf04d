# Training base: a horizontal figure-eight through the start point; the reference starts
# moving at about 1.3 m/s while the vehicle is at rest (a start that provokes overshoot), with
# the heading swinging +-0.6 rad.
name: figure8
description: Training figure-eight, 1.5 m by 0.75 m, 0.6 rad/s, yaw 0.6 sin(0.6 t) rad.
duration: 8.0
constants: {A: 1.5, w: 0.6}
reference:
  kind: position
  position: [A*sin(w*t), A*sin(2*w*t)/2, 0]
  yaw: 0.6*sin(w*t)
metrics:
  transient: 2.0
