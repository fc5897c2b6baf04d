# Tuned gains of the pair pid + pid: an overlay on the `settling` preset
# (settling + this file; --params tuned picks it for this pair). Generated, do not edit: docs/tuning.md.
# Command: hexrotor-tune --all --trials 100 --seed 17 --workers 2 --plots docs/tuning --no-progress
# Campaign: train (60 samples); search space: tuning_space.yaml
# Budget: 100 trials, TPE sampler seed 17; best: trial 78
# Objective (docs/tuning.md, lower is better): 4.3927 (position 1.104, attitude 1.001, chatter 0.897, saturation 0.057, divergence 0.000, failures 1.333); the settling preset's gains: 11.2465
# Training success (0.1 m / 5 deg after the transient): 73.3%
# Date: 2026-12-16 06:08 UTC
/**/position_node:
  ros__parameters:
    controller: pid
    governor: {accel_xy: 3.30981, velocity_gain: 6.63509}
    pid:
      kp: [15.4072, 15.4072, 26.5084]
      ki: [0.0840377, 0.0840377, 4.56513]
      kd: [2.97341, 2.97341, 3.38573]
/**/attitude_node:
  ros__parameters:
    controller: pid
    command_filter:
      rate_feedforward: [0.0, 0.0, 1.0]
      natural_frequency: 37.244
      damping: 0.976264
    pid:
      kp: [289.682, 289.682, 38.0712]
      ki: [6.13251, 6.13251, 4.31477]
      kd: [43.6982, 43.6982, 4.36693]
