# Tuned gains of the pair smc + smc: an overlay on the `settling` preset
# (settling + this file; --params tuned picks it for this pair). Generated, do not edit: docs/tuning.md.
# Command: hexrotor-tune --all --trials 100 --seed 17 --workers 2 --plots docs/tuning --no-progress
# Campaign: train (32 samples); search space: tuning_space.yaml
# Budget: 100 trials, TPE sampler seed 17; best: trial 98
# Objective (docs/tuning.md, lower is better): 4.4474 (position 1.135, attitude 1.378, chatter 1.884, saturation 0.051, divergence 0.000); the settling preset's gains: 27.9321
# Training success (0.1 m / 5 deg after the transient): 50.0%
# Date: 2026-12-16 03:56 UTC
/**/position_node:
  ros__parameters:
    controller: smc
    governor: {accel_xy: 3.95359, velocity_gain: 2.18038}
    smc:
      lam: [1.35511, 1.35511, 2.07833]
      ks: [7.16252, 7.16252, 13.6821]
      K: [0.533286, 0.533286, 0.533286]
      boundary: 0.242495
/**/attitude_node:
  ros__parameters:
    controller: smc
    command_filter: {natural_frequency: 18.8315}
    smc:
      c: [6.60036, 6.60036, 21.7057]
      ks: [48.3066, 48.3066, 1.39685]
      K: [4.72054, 4.72054, 4.72054]
      boundary: 1.06996
