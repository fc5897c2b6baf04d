# Overlay (part of preset `settling` = paper + bounded + shtessel + governor): the position
# reference starts at the vehicle's state and joins the scenario's along a bounded-acceleration
# braking curve, so TA-SMRC's steep surface is never asked for an approach the tilt limit
# cannot brake. Why and what it buys: docs/controllers.md ("TA-SMRC under saturation").
/**/position_node:
  ros__parameters:
    governor:
      enabled: true              # paper: off
      accel_xy: 2.0              # m/s^2
      accel_z: 2.0               # m/s^2
      slope: 2.0                 # 1/s
      velocity_gain: 8.0         # 1/s
