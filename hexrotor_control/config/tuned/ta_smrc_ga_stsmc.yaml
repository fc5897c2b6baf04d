# Tuned gains of the pair ta_smrc + ga_stsmc: an overlay on the `settling` preset
# (settling + this file; --params tuned picks it for this pair). Generated, do not edit: docs/tuning.md.
# Command: hexrotor-tune --all --trials 100 --seed 17 --workers 2 --storage sqlite:///runs/tune/tune.db --plots docs/tuning --no-progress
# Campaign: train (32 samples); search space: tuning_space.yaml
# Budget: 100 trials, TPE sampler seed 17; best: trial 81
# Objective (docs/tuning.md, lower is better): 6.9029 (position 1.161, attitude 3.671, chatter 2.048, saturation 0.023, divergence 0.000); the settling preset's gains: 15.5320
# Training success (0.1 m / 5 deg after the transient): 62.5%
# Date: 2026-12-16 03:33 UTC
/**/position_node:
  ros__parameters:
    controller: ta_smrc
    governor: {accel_xy: 2.07391, velocity_gain: 1.77735}
    ta_smrc:
      c1: [1.19105, 1.19105, 7.87057]
      c2: [1.70065, 1.70065, 0.607578]
      a: [0.55423, 0.55423, 0.814069]
      k: 3.65665
      singularity_eps: 1.364
      reaching_eps: 0.149908
/**/attitude_node:
  ros__parameters:
    controller: ga_stsmc
    command_filter: {natural_frequency: 25.3318}
    ga_stsmc:
      c3: [32.1642, 32.1642, 5.95419]
      k1_min: 0.965057
      shtessel_rate: 1.12664
      shtessel_epsilon: 0.919527
      noise_gain: 1.89859
      linear_gain: 7.02141
