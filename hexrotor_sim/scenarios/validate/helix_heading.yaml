# Validation base (campaign `validate`, never flown by hexrotor-tune): a wide, slow helix
# flown nose-first (the heading turns with the path: a constant yaw rate of 0.35 rad/s).
name: helix_heading
description: Validation helix, r = 2 m, 0.35 rad/s, climb 0.1 m/s, heading along the path.
duration: 10.0
constants: {r: 2.0, w: 0.35, h: 0.1}
reference:
  kind: position
  position: [r*sin(w*t), r*(1 - cos(w*t)), h*t]
  yaw: w*t
metrics:
  transient: 2.0
