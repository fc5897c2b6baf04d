# Stress base: a widening spiral flown down from 2 m, heading turning steadily.
name: spiral_descent
description: Stress spiral, radius growing 0.5 to 1.5 m over 10 s at 0.6 rad/s, descending 0.2 m/s from 2 m, yaw rate 0.25 rad/s.
duration: 10.0
constants: {w: 0.6}
reference:
  kind: position
  position: [(0.5 + 0.1*t)*sin(w*t), (0.5 + 0.1*t)*(1 - cos(w*t)), 2 - 0.2*t]
  yaw: 0.25*t
initial_state:
  position: [0.0, 0.0, 2.0]
metrics:
  transient: 2.0
