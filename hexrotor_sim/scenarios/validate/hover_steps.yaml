# Validation base: hover with smooth steps at other times and amplitudes than the training one.
name: hover_steps
description: Validation hover with smooth steps, 0.6 m in y at 3 s, -0.5 m in x at 4.5 s, 0.8 rad yaw at 5.5 s, -0.4 m in z at 7 s.
duration: 10.0
constants: {W: 0.5}
reference:
  kind: position
  position: [-0.5*0.5*(1 + tanh((t - 4.5)/W)), 0.6*0.5*(1 + tanh((t - 3)/W)), -0.4*0.5*(1 + tanh((t - 7)/W))]
  yaw: 0.8*0.5*(1 + tanh((t - 5.5)/W))
metrics:
  transient: 2.0
