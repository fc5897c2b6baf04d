# Settling check beyond the paper (docs/scenarios.md): hover at the origin while the yaw
# setpoint turns at a constant 0.5 rad/s for 40 s, no noise, no disturbance.
name: yaw_ramp
description: 'Hover at the origin, yaw setpoint at a constant 0.5 rad/s, 40 s.'
duration: 40.0
reference:
  kind: position
  position: [0, 0, 0]
  yaw: 0.5*t
metrics:
  transient: 10.0
