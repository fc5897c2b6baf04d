# Tuned gains of the pair smc + smc: an overlay on the `settling` preset
# (settling + this file; --params tuned picks it for this pair). Generated, do not edit: docs/tuning.md.
# Command: hexrotor-tune --all --trials 100 --seed 17 --workers 2 --storage sqlite:///runs/tune/tune.db --plots docs/tuning --no-progress
# Campaign: train (32 samples); search space: tuning_space.yaml
# Budget: 100 trials, TPE sampler seed 17; best: trial 66
# Objective (docs/tuning.md, lower is better): 8.0923 (position 1.742, attitude 4.341, chatter 1.961, saturation 0.048, divergence 0.000); the settling preset's gains: 31.7728
# Training success (0.1 m / 5 deg after the transient): 31.2%
# Date: 2026-12-16 03:33 UTC
/**/position_node:
  ros__parameters:
    controller: smc
    governor: {accel_xy: 3.37644, velocity_gain: 4.85057}
    smc:
      lam: [3.46497, 3.46497, 5.52213]
      ks: [1.79828, 1.79828, 2.98198]
      K: [0.689857, 0.689857, 0.689857]
      boundary: 0.717712
/**/attitude_node:
  ros__parameters:
    controller: smc
    command_filter: {natural_frequency: 24.8369}
    smc:
      c: [25.651, 25.651, 3.26215]
      ks: [4.16027, 4.16027, 5.52277]
      K: [0.11845, 0.11845, 0.11845]
      boundary: 0.856663
