# Validation base: up 3 m and back down while drifting forward, with a constant yaw rate.
name: climb_descend
description: Validation climb and descent of 3 m at 0.5 rad/s, 0.4 m/s forward, yaw rate -0.3 rad/s.
duration: 10.0
reference:
  kind: position
  position: [0.4*t, 0, 1.5*(1 - cos(0.5*t))]
  yaw: -0.3*t
metrics:
  transient: 2.0
