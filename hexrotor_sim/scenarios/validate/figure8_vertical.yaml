# Validation base: a vertical figure-eight in the x-z plane.
name: figure8_vertical
description: Validation vertical figure-eight, 2 m by 0.5 m, 0.4 rad/s.
duration: 10.0
constants: {A: 2.0, w: 0.4}
reference:
  kind: position
  position: [A*sin(w*t), 0, A*sin(2*w*t)/4]
  yaw: 0
metrics:
  transient: 2.0
