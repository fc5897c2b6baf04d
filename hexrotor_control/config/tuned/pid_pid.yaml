# Tuned gains of the pair pid + pid: an overlay on the `settling` preset
# (settling + this file; --params tuned picks it for this pair). Generated, do not edit: docs/tuning.md.
# Command: hexrotor-tune --all --trials 100 --seed 17 --workers 2 --plots docs/tuning --no-progress
# Campaign: train (32 samples); search space: tuning_space.yaml
# Budget: 100 trials, TPE sampler seed 17; best: trial 85
# Objective (docs/tuning.md, lower is better): 2.1812 (position 0.643, attitude 1.102, chatter 0.430, saturation 0.006, divergence 0.000); the settling preset's gains: 6.0521
# Training success (0.1 m / 5 deg after the transient): 84.4%
# Date: 2026-12-16 04:00 UTC
/**/position_node:
  ros__parameters:
    controller: pid
    governor: {accel_xy: 1.97996, velocity_gain: 7.63813}
    pid:
      kp: [11.6745, 11.6745, 20.9276]
      ki: [14.5624, 14.5624, 12.4557]
      kd: [5.08161, 5.08161, 5.23426]
/**/attitude_node:
  ros__parameters:
    controller: pid
    command_filter: {natural_frequency: 30.4422}
    pid:
      kp: [146.757, 146.757, 15.3735]
      ki: [0.166202, 0.166202, 8.99781]
      kd: [23.2679, 23.2679, 15.6274]
