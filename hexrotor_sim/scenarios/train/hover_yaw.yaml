# Training base (added after the first validation, docs/tuning.md): hover with large yaw steps
# out and back and a diagonal step while yawed. Smooth steps 0.5 (1 + tanh((t - T)/W)) as in
# hover_steps.
name: hover_yaw
description: Training hover with a 1 rad yaw step at 2.5 s, a 0.5 m x and 0.5 m y (diagonal) step at 4 s, and the yaw back at 6 s.
duration: 8.0
constants: {W: 0.5}
reference:
  kind: position
  position: [0.5*0.5*(1 + tanh((t - 4)/W)), 0.5*0.5*(1 + tanh((t - 4)/W)), 0]
  yaw: 0.5*(1 + tanh((t - 2.5)/W)) - 0.5*(1 + tanh((t - 6)/W))
metrics:
  transient: 2.0
