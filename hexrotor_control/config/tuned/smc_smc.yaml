# Tuned gains of the pair smc + smc: an overlay on the `settling` preset
# (settling + this file; --params tuned picks it for this pair). Generated, do not edit: docs/tuning.md.
# Command: hexrotor-tune --all --trials 100 --seed 17 --workers 2 --plots docs/tuning --no-progress
# Campaign: train (60 samples); search space: tuning_space.yaml
# Budget: 100 trials, TPE sampler seed 17; best: trial 73
# Objective (docs/tuning.md, lower is better): 6.4192 (position 0.876, attitude 1.082, chatter 2.960, saturation 0.335, divergence 0.000, failures 1.167); the settling preset's gains: 30.1805
# Training success (0.1 m / 5 deg after the transient): 76.7%
# Date: 2026-12-24 20:42 UTC
/**/position_node:
  ros__parameters:
    controller: smc
    governor: {accel_xy: 4.87513, velocity_gain: 7.4919}
    smc:
      lam: [4.3637, 4.3637, 4.94749]
      ks: [0.85372, 0.85372, 3.82213]
      K: [1.57719, 1.57719, 1.57719]
      boundary: 0.443967
/**/attitude_node:
  ros__parameters:
    controller: smc
    command_filter:
      rate_feedforward: [0.0, 0.0, 1.0]
      natural_frequency: 26.1102
      damping: 0.642066
    smc:
      c: [4.99486, 4.99486, 54.0878]
      ks: [26.7763, 26.7763, 0.685693]
      K: [0.159676, 0.159676, 0.159676]
      boundary: 0.517534
