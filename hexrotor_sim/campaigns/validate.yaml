# Validation campaign (docs/tuning.md): the same kinds of uncertainty as train.yaml, drawn
# with another seed, on five other references of 10 s. hexrotor-tune never flies it; the
# presets are judged on it side by side:
# Run: hexrotor-campaign validate --params paper,bounded,tuned --workers 2 --out docs/campaign/validate
name: validate
description: >-
  Validation campaign (never tuned on): five 10 s references (helix flown nose-first, vertical
  figure-eight, climb and descent with yaw rate, hover with steps, circle with heading swing),
  60 samples each, with the training campaign's kinds of uncertainty drawn with another seed.
bases:
  - {scenario: validate/helix_heading, samples: 60}
  - {scenario: validate/figure8_vertical, samples: 60}
  - {scenario: validate/climb_descend, samples: 60}
  - {scenario: validate/hover_steps, samples: 60}
  - {scenario: validate/circle_yaw, samples: 60}
seed: 4242
params: bounded
pairs:
  - [ta_smrc, ga_stsmc]
  - [smc, smc]
  - [pid, pid]
success: {pos_max: 0.1, att_max_deg: 5.0}
# the training campaign's uncertainty, word for word but for the training's rotor lag (another seed draws other samples)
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
batch_size: 250
