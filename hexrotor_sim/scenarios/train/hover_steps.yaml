# Training base: hover with smooth steps in x, z, y and yaw. A step is 0.5 (1 + tanh((t - T)/W)):
# a reference needs two derivatives, so a hard step (Heaviside) is refused.
name: hover_steps
description: Training hover with smooth steps, 0.8 m in x at 3 s, 0.5 m up at 4 s, -0.5 m in y at 5 s, 0.5 rad yaw at 5.5 s.
duration: 8.0
constants: {W: 0.5}    # s; with 0.3 s the pitch setpoint of the 0.8 m step swung ~20 deg in a few tenths of a second, faster than any pair's
                       # attitude loop followed: 13-21 deg pitch error for all three, which alone set the objective's attitude quantile
reference:
  kind: position
  position: [0.8*0.5*(1 + tanh((t - 3)/W)), -0.5*0.5*(1 + tanh((t - 5)/W)), 0.5*0.5*(1 + tanh((t - 4)/W))]
  yaw: 0.5*0.5*(1 + tanh((t - 5.5)/W))
metrics:
  transient: 2.0
