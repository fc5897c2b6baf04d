# Stress campaign (docs/campaigns.md): outside what train.yaml draws and never tuned on: four other references,
# stronger steps, persistent and sinusoidal disturbances, Dryden turbulence, heavier and lighter vehicles, larger
# inertia and rotor errors, a rotor lag, more noise, a partial rotor loss on a random rotor. Judged beside validate:
# Run: hexrotor-campaign validate stress --params paper,bounded,settling,tuned --workers 2 --out docs/campaign
name: stress
description: >-
  Stress campaign (never tuned on, outside the training distribution): four 10 s references of their own (climbing
  3-D lemniscate, widening spiral descent, dash-and-stop with a heading flip, fast rising orbit), 50 samples each;
  steps up to 1.2 m/s^2, persistent disturbances up to 0.8 and sinusoids up to 1.6 times the paper's per axis, d_w up
  to 1.6 times, Dryden turbulence up to W20 = 10 m/s (between light and moderate), mass -25 % to +35 %, inertia
  +-35 %, Ct and Cm +-8 %, rotor lag 10-35 ms, odometry noise up to 1.25 times the robustness case's, a 20-40 %
  thrust loss of a random rotor at 3-7 s in one sample out of three, a larger start mismatch.
bases:
  - {scenario: stress/lemniscate_climb, samples: 50}
  - {scenario: stress/spiral_descent, samples: 50}
  - {scenario: stress/dash_and_stop, samples: 50}
  - {scenario: stress/orbit_fast, samples: 50}
seed: 9090
params: bounded
pairs:
  - [ta_smrc, ga_stsmc]
  - [smc, smc]
  - [pid, pid]
success: {pos_max: 0.1, att_max_deg: 5.0}
set:
  # d_v (m/s^2, world): persistent (d*) + a step at ts (s*) + the paper's helix sinusoids scaled by kv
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
  wind.drag_coefficient: 0.3
  wind.dryden: {w20: 0.0, airspeed: 5.0}
  faults: [{rotor: 1, time: 4.0, efficiency: 1.0}]
vary:
  initial_state.position: {normal: [0.0, 0.12], size: 3}
  initial_state.velocity: {normal: [0.0, 0.25], size: 3}
  initial_state.attitude: {normal: [0.0, 0.04], size: 3}
  constants.dx: {uniform: [-0.8, 0.8]}
  constants.dy: {uniform: [-0.8, 0.8]}
  constants.dz: {uniform: [-0.8, 0.8]}
  constants.sx: {uniform: [-1.2, 1.2]}
  constants.sy: {uniform: [-1.2, 1.2]}
  constants.sz: {uniform: [-1.2, 1.2]}
  constants.ts: {uniform: [3.0, 7.0]}
  constants.kv: {uniform: [0.5, 1.6]}
  constants.fv: {uniform: [0.5, 2.0]}
  constants.kw: {uniform: [0.5, 1.6]}
  constants.fw: {uniform: [0.5, 2.0]}
  disturbance.angular_acceleration:
    choice:
      - [kw*(0.2 + 0.2*sin(fw*t)), kw*(0.15 + 0.1*sin(fw*t)), kw*0.1*sin(fw*t)]
      - [kw*(0.2 + 0.2*sin(fw*t)), kw*(0.15 + 0.1*sin(fw*t)), kw*0.1*sin(fw*t)]
      - [kw*ln(1 + t), kw*ln(1 + t), kw*ln(1 + 2*t)]
  wind.dryden.w20: {uniform: [0.0, 10.0]}
  wind.dryden.heading: {uniform: [-3.1416, 3.1416]}
  vehicle.mass_scale: {uniform: [0.75, 1.35]}
  vehicle.inertia_scale: {uniform: [0.65, 1.35], size: 3}
  vehicle.thrust_coefficient_scale: {uniform: [0.92, 1.08]}
  vehicle.moment_coefficient_scale: {uniform: [0.92, 1.08]}
  vehicle.motor_time_constant: {uniform: [0.01, 0.035]}
  odometry_noise.position: {uniform: [0.0, 0.0125]}
  odometry_noise.velocity: {uniform: [0.0, 0.025]}
  odometry_noise.attitude: {uniform: [0.0, 0.0044]}
  odometry_noise.angular_velocity: {uniform: [0.0, 0.0125]}
  faults.0.rotor: {choice: [1, 2, 3, 4, 5, 6]}
  faults.0.time: {uniform: [3.0, 7.0]}
  faults.0.efficiency: {choice: [1.0, 1.0, 0.6, 0.7, 0.8, 1.0]}
batch_size: 250
