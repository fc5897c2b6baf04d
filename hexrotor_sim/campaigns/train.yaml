# Training campaign of hexrotor-tune (docs/tuning.md): what users fly, small enough to fly
# once per trial. Five references of 8 s (a helix, a figure-eight with a heading swing, a
# climb with a yaw rate, hover with steps in x, y, z and yaw, hover with 1 rad yaw steps and a
# diagonal step), 12 samples each (widened from four references of 8 samples after a first
# validation: docs/tuning.md), each with its own draws of: start mismatch in
# position, velocity and attitude; persistent, step and sinusoidal disturbances of up to
# 2 m/s^2 per axis; the paper's d_w (the helix's or the position scenario's, scaled);
# mass +-20 %, inertia +-30 % per axis, Ct and Cm +-5 %; odometry noise up to the level of
# robustness/helix_noise; a partial loss of one rotor (not told to the mixer) in one sample
# out of three; a rotor lag of 0-30 ms. The validation campaign (validate.yaml) has other references and another
# seed, and is never flown by the tuner.
# Run: hexrotor-campaign train --params bounded     (or: hexrotor-tune --all)
name: train
description: >-
  Training campaign of hexrotor-tune: five 8 s references (helix, figure-eight with heading swing,
  climb with yaw rate, hover with steps in x, y, z and yaw, hover with 1 rad yaw steps and a diagonal step), 12 samples each,
  start mismatch, persistent, step and
  sinusoidal disturbances up to 2 m/s^2 per axis, the paper's d_w, mass +-20 %, inertia +-30 %,
  odometry noise, a partial rotor loss in one sample out of three, a rotor lag of 0-30 ms.
bases:
  - {scenario: train/helix_fast, samples: 12}
  - {scenario: train/figure8, samples: 12}
  - {scenario: train/climb_yaw, samples: 12}
  - {scenario: train/hover_steps, samples: 12}
  - {scenario: train/hover_yaw, samples: 12}
seed: 1701
params: bounded
pairs:
  - [ta_smrc, ga_stsmc]
  - [smc, smc]
  - [pid, pid]
success: {pos_max: 0.1, att_max_deg: 5.0}
set:
  # d_v (m/s^2, world): persistent (d*) + a step at ts (s*) + the paper's helix sinusoids scaled by kv; <= 2 m/s^2 per axis
  constants.kv: 1.0
  constants.fv: 1.0
  constants.kw: 1.0
  constants.fw: 1.0
  constants.ts: 4.0
  constants.dx: 0.0
  constants.dy: 0.0
  constants.dz: 0.0
  constants.sx: 0.0
  constants.sy: 0.0
  constants.sz: 0.0
  disturbance.acceleration:
    - dx + sx*0.5*(1 + tanh((t - ts)/0.05)) + kv*0.5*sin(fv*0.5*t)
    - dy + sy*0.5*(1 + tanh((t - ts)/0.05)) + kv*0.5*cos(fv*0.3*t + pi/4)
    - dz + sz*0.5*(1 + tanh((t - ts)/0.05)) + kv*0.2
vary:
  initial_state.position: {normal: [0.0, 0.1], size: 3}
  initial_state.velocity: {normal: [0.0, 0.2], size: 3}
  initial_state.attitude: {normal: [0.0, 0.03], size: 3}
  constants.dx: {uniform: [-0.6, 0.6]}
  constants.dy: {uniform: [-0.6, 0.6]}
  constants.dz: {uniform: [-0.6, 0.6]}
  constants.sx: {uniform: [-0.8, 0.8]}
  constants.sy: {uniform: [-0.8, 0.8]}
  constants.sz: {uniform: [-0.8, 0.8]}
  constants.ts: {uniform: [3.0, 6.0]}
  constants.kv: {uniform: [0.0, 1.2]}
  constants.fv: {uniform: [0.5, 1.5]}
  constants.kw: {uniform: [0.0, 1.2]}
  constants.fw: {uniform: [0.5, 1.5]}
  # d_w (rad/s^2, body): the helix scenario's (paper §4.4) or the position scenario's (§4.2), scaled by kw
  disturbance.angular_acceleration:
    choice:
      - [kw*(0.2 + 0.2*sin(fw*t)), kw*(0.15 + 0.1*sin(fw*t)), kw*0.1*sin(fw*t)]
      - [kw*(0.2 + 0.2*sin(fw*t)), kw*(0.15 + 0.1*sin(fw*t)), kw*0.1*sin(fw*t)]
      - [kw*ln(1 + t), kw*ln(1 + t), kw*ln(1 + 2*t)]
  vehicle.mass_scale: {uniform: [0.8, 1.2]}
  vehicle.inertia_scale: {uniform: [0.7, 1.3], size: 3}
  vehicle.thrust_coefficient_scale: {uniform: [0.95, 1.05]}
  vehicle.moment_coefficient_scale: {uniform: [0.95, 1.05]}
  odometry_noise.position: {uniform: [0.0, 0.01]}
  odometry_noise.velocity: {uniform: [0.0, 0.02]}
  odometry_noise.attitude: {uniform: [0.0, 0.0035]}
  odometry_noise.angular_velocity: {uniform: [0.0, 0.01]}
  faults: {choice: [[], [], [], [], [{rotor: 1, time: 4.0, efficiency: 0.6}], [{rotor: 4, time: 5.0, efficiency: 0.7}]]}
  # rotor lag (s; the nominal airframe's rotors have none): only here, not in validate.yaml (added with the widening, docs/tuning.md)
  vehicle.motor_time_constant: {uniform: [0.0, 0.03]}
batch_size: 250
