# Stress base: a fast orbit (1 rad/s, r = 1 m), rising and falling, heading turning with it.
name: orbit_fast
description: Stress orbit, r = 1 m at 1 rad/s, rising 1 m and down again, heading turning with the orbit, starting at rest.
duration: 10.0
constants: {r: 1.0, w: 1.0}
reference:
  kind: position
  position: [r*sin(w*t), r*(1 - cos(w*t)), 0.5*(1 - cos(0.5*t))]
  yaw: w*t
metrics:
  transient: 2.0
