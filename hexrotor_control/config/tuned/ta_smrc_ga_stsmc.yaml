# Tuned gains of the pair ta_smrc + ga_stsmc: an overlay on the `settling` preset
# (settling + this file; --params tuned picks it for this pair). Generated, do not edit: docs/tuning.md.
# Command: hexrotor-tune --all --trials 100 --seed 17 --workers 2 --plots docs/tuning --no-progress
# Campaign: train (32 samples); search space: tuning_space.yaml
# Budget: 100 trials, TPE sampler seed 17; best: trial 95
# Objective (docs/tuning.md, lower is better): 3.6994 (position 0.631, attitude 1.097, chatter 1.922, saturation 0.049, divergence 0.000); the settling preset's gains: 8.1047
# Training success (0.1 m / 5 deg after the transient): 71.9%
# Date: 2026-12-16 03:48 UTC
/**/position_node:
  ros__parameters:
    controller: ta_smrc
    governor: {accel_xy: 2.00079, velocity_gain: 4.65208}
    ta_smrc:
      c1: [3.76476, 3.76476, 10.1687]
      c2: [2.7898, 2.7898, 0.236125]
      a: [0.97402, 0.97402, 2.55735]
      k: 1.87938
      singularity_eps: 3.67057
      reaching_eps: 0.247677
/**/attitude_node:
  ros__parameters:
    controller: ga_stsmc
    command_filter: {natural_frequency: 22.9334}
    ga_stsmc:
      c3: [11.8784, 11.8784, 3.2143]
      k1_min: 1.02592
      shtessel_rate: 4.20521
      shtessel_epsilon: 4.05708
      noise_gain: 1.56265
      linear_gain: 11.3275
