# Training base (hexrotor-tune, campaign `train`): a faster, wider helix than the paper's,
# starting where the vehicle starts but already moving (1.05 m/s along x, 0.3 m/s up).
name: helix_fast
description: Training helix, r = 1.5 m, 0.7 rad/s, climb 0.3 m/s.
duration: 8.0
constants: {r: 1.5, w: 0.7, h: 0.3}
reference:
  kind: position
  position: [r*sin(w*t), r*(1 - cos(w*t)), h*t]
  yaw: 0
metrics:
  transient: 2.0
