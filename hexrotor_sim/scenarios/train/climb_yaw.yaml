# Training base: a climb at 0.6 m/s with a constant yaw rate of 0.4 rad/s (a reference
# on which the paper's monotone GA-STSMC gains keep growing) and a slow sideways swing.
name: climb_yaw
description: Training climb at 0.6 m/s, yaw rate 0.4 rad/s, 0.5 m sideways swing.
duration: 8.0
constants: {vz: 0.6, wy: 0.4}
reference:
  kind: position
  position: [0.5*(1 - cos(0.5*t)), 0, vz*t]
  yaw: wy*t
metrics:
  transient: 2.0
