# Tuned gains of the pair pid + pid: an overlay on the `settling` preset
# (settling + this file; --params tuned picks it for this pair). Generated, do not edit: docs/tuning.md.
# Command: hexrotor-tune --all --trials 100 --seed 17 --workers 2 --storage sqlite:///runs/tune/tune.db --plots docs/tuning --no-progress
# Campaign: train (32 samples); search space: tuning_space.yaml
# Budget: 100 trials, TPE sampler seed 17; best: trial 95
# Objective (docs/tuning.md, lower is better): 5.5781 (position 1.582, attitude 2.680, chatter 1.286, saturation 0.031, divergence 0.000); the settling preset's gains: 11.4655
# Training success (0.1 m / 5 deg after the transient): 15.6%
# Date: 2026-12-16 03:33 UTC
/**/position_node:
  ros__parameters:
    controller: pid
    governor: {accel_xy: 2.23639, velocity_gain: 1.18547}
    pid:
      kp: [8.98453, 8.98453, 19.8997]
      ki: [1.84285, 1.84285, 6.84234]
      kd: [3.88129, 3.88129, 1.93511]
/**/attitude_node:
  ros__parameters:
    controller: pid
    command_filter: {natural_frequency: 38.4553}
    pid:
      kp: [775.357, 775.357, 50.0819]
      ki: [1.32077, 1.32077, 64.4363]
      kd: [55.3755, 55.3755, 2.32083]
