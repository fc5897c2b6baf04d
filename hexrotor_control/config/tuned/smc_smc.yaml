# Tuned gains of the pair smc + smc: an overlay on the `settling` preset
# (settling + this file; --params tuned picks it for this pair). Generated, do not edit: docs/tuning.md.
# Command: hexrotor-tune --all --trials 100 --seed 17 --workers 2 --plots docs/tuning --no-progress
# Campaign: train (60 samples); search space: tuning_space.yaml
# Budget: 100 trials, TPE sampler seed 17; best: trial 92
# Objective (docs/tuning.md, lower is better): 5.5934 (position 1.065, attitude 1.079, chatter 1.737, saturation 0.129, divergence 0.000, failures 1.583); the settling preset's gains: 29.3467
# Training success (0.1 m / 5 deg after the transient): 68.3%
# Date: 2026-12-16 06:05 UTC
/**/position_node:
  ros__parameters:
    controller: smc
    governor: {accel_xy: 2.70488, velocity_gain: 5.04848}
    smc:
      lam: [5.68672, 5.68672, 2.95832]
      ks: [1.21199, 1.21199, 15.7275]
      K: [1.24779, 1.24779, 1.24779]
      boundary: 0.870646
/**/attitude_node:
  ros__parameters:
    controller: smc
    command_filter:
      rate_feedforward: [0.0, 0.0, 1.0]
      natural_frequency: 20.7073
      damping: 0.532038
    smc:
      c: [4.43667, 4.43667, 3.40771]
      ks: [30.846, 30.846, 3.30461]
      K: [3.7052, 3.7052, 3.7052]
      boundary: 0.457426
