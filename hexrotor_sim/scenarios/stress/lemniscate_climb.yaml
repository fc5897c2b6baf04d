# Stress base: a figure-eight tilted in 3-D, climbing, with the nose along x swinging (a reference no campaign tunes on).
name: lemniscate_climb
description: Stress lemniscate 1.8 x 0.9 m at 0.5 rad/s, 0.4 m vertical swing at 1 rad/s, climbing 0.15 m/s, yaw 0.5 sin(0.4 t).
duration: 10.0
constants: {a: 1.8, w: 0.5}
reference:
  kind: position
  position: [a*sin(w*t), 0.5*a*sin(2*w*t), 0.15*t + 0.4*sin(w*t)**2]
  yaw: 0.5*sin(0.4*t)
metrics:
  transient: 2.0
