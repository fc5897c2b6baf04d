# Validation base: a level circle at 0.8 rad/s with the heading swinging +-0.7 rad.
name: circle_yaw
description: Validation circle, r = 1.2 m, 0.8 rad/s, yaw 0.7 sin(0.6 t) rad.
duration: 10.0
constants: {r: 1.2, w: 0.8}
reference:
  kind: position
  position: [r*sin(w*t), r*(1 - cos(w*t)), 0]
  yaw: 0.7*sin(0.6*t)
metrics:
  transient: 2.0
