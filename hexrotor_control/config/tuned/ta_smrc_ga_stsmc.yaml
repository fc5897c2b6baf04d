# Tuned gains of the pair ta_smrc + ga_stsmc: an overlay on the `settling` preset
# (settling + this file; --params tuned picks it for this pair). Generated, do not edit: docs/tuning.md.
# Command: hexrotor-tune --all --trials 100 --seed 17 --workers 2 --plots docs/tuning --no-progress
# Campaign: train (60 samples); search space: tuning_space.yaml
# Budget: 100 trials, TPE sampler seed 17; best: trial 80
# Objective (docs/tuning.md, lower is better): 3.6158 (position 0.644, attitude 0.972, chatter 1.544, saturation 0.039, divergence 0.000, failures 0.417); the settling preset's gains: 11.5666
# Training success (0.1 m / 5 deg after the transient): 91.7%
# Date: 2026-12-24 20:38 UTC
/**/position_node:
  ros__parameters:
    controller: ta_smrc
    governor: {accel_xy: 2.68561, velocity_gain: 3.88869}
    ta_smrc:
      c1: [1.0407, 1.0407, 6.98329]
      c2: [0.534382, 0.534382, 0.705838]
      a: [1.57288, 1.57288, 1.2478]
      k: 7.58988
      singularity_eps: 0.0275812
      reaching_eps: 0.738167
/**/attitude_node:
  ros__parameters:
    controller: ga_stsmc
    command_filter:
      rate_feedforward: [0.0, 0.0, 1.0]
      natural_frequency: 20.6562
      damping: 0.717568
    ga_stsmc:
      c3: [4.80025, 4.80025, 3.60603]
      k1_min: 1.30318
      shtessel_rate: 7.80968
      shtessel_epsilon: 0.883042
      noise_gain: 1.5135
      linear_gain: 10.3319
