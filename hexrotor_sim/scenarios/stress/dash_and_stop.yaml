# Stress base: hover, a 1.5 m dash in x with a 1 m sidestep in y, then back, with a heading flip (larger and faster steps than any other base).
name: dash_and_stop
description: Stress hover with smooth steps, 1.5 m in x at 3 s (W 0.6 s), 1 m in y at 4.5 s, 1.2 rad yaw at 5 s, back in x at 7 s.
duration: 10.0
constants: {W: 0.6}
reference:
  kind: position
  position: [1.5*0.5*(1 + tanh((t - 3)/W)) - 1.5*0.5*(1 + tanh((t - 7)/W)), 0.5*(1 + tanh((t - 4.5)/W)), 0]
  yaw: 1.2*0.5*(1 + tanh((t - 5)/W))
metrics:
  transient: 2.0
