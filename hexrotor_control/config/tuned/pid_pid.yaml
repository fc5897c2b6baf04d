# Tuned gains of the pair pid + pid: an overlay on the `settling` preset
# (settling + this file; --params tuned picks it for this pair). Generated, do not edit: docs/tuning.md.
# Command: hexrotor-tune --all --trials 100 --seed 17 --workers 2 --plots docs/tuning --no-progress
# Campaign: train (60 samples); search space: tuning_space.yaml
# Budget: 100 trials, TPE sampler seed 17; best: trial 97
# Objective (docs/tuning.md, lower is better): 3.9995 (position 0.879, attitude 1.148, chatter 0.543, saturation 0.013, divergence 0.000, failures 1.417); the settling preset's gains: 11.3229
# Training success (0.1 m / 5 deg after the transient): 71.7%
# Date: 2026-12-24 20:47 UTC
/**/position_node:
  ros__parameters:
    controller: pid
    governor: {accel_xy: 2.35219, velocity_gain: 5.4146}
    pid:
      kp: [14.1059, 14.1059, 26.9363]
      ki: [6.46925, 6.46925, 1.76147]
      kd: [3.47914, 3.47914, 3.56771]
/**/attitude_node:
  ros__parameters:
    controller: pid
    command_filter:
      rate_feedforward: [0.0, 0.0, 1.0]
      natural_frequency: 33.9713
      damping: 0.995625
    pid:
      kp: [133.94, 133.94, 30.3124]
      ki: [0.486577, 0.486577, 2.19508]
      kd: [33.4539, 33.4539, 5.72941]
