# Tuned gains of the pair ta_smrc + ga_stsmc: an overlay on the `settling` preset
# (settling + this file; --params tuned picks it for this pair). Generated, do not edit: docs/tuning.md.
# Command: hexrotor-tune --all --trials 100 --seed 17 --workers 2 --plots docs/tuning --no-progress
# Campaign: train (60 samples); search space: tuning_space.yaml
# Budget: 100 trials, TPE sampler seed 17; best: trial 76
# Objective (docs/tuning.md, lower is better): 3.2220 (position 0.563, attitude 0.928, chatter 1.539, saturation 0.025, divergence 0.000, failures 0.167); the settling preset's gains: 11.6827
# Training success (0.1 m / 5 deg after the transient): 96.7%
# Date: 2026-12-16 06:03 UTC
/**/position_node:
  ros__parameters:
    controller: ta_smrc
    governor: {accel_xy: 1.80509, velocity_gain: 3.45762}
    ta_smrc:
      c1: [3.23354, 3.23354, 1.72395]
      c2: [0.312808, 0.312808, 0.760727]
      a: [1.05194, 1.05194, 2.89245]
      k: 7.78512
      singularity_eps: 0.0321876
      reaching_eps: 0.45922
/**/attitude_node:
  ros__parameters:
    controller: ga_stsmc
    command_filter:
      rate_feedforward: [0.0, 0.0, 1.0]
      natural_frequency: 20.1159
      damping: 0.574508
    ga_stsmc:
      c3: [4.28702, 4.28702, 3.8798]
      k1_min: 0.76579
      shtessel_rate: 23.5272
      shtessel_epsilon: 1.11561
      noise_gain: 4.4357
      linear_gain: 19.7456
