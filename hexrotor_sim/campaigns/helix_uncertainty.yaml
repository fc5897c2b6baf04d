# Monte Carlo campaign over the helix (paper §4.4): plant parameter errors against the
# controllers' nominal model, disturbance amplitudes and frequencies, wind, sensor noise,
# a partial rotor failure in a tenth of the samples, and the initial state.
# Run: hexrotor-campaign helix_uncertainty --workers 2 --out docs/campaign
name: helix_uncertainty
description: >-
  The helix with mass +-20 %, inertia +-30 % per axis, Ct and Cm +-10 %, arm length +-5 %,
  disturbance amplitudes 0-2x the paper's and frequencies +-50 %, a steady wind of up to
  about 1 m/s through linear drag, odometry noise, a 50 % loss of rotor 1 at 5 s in one
  sample out of ten (the mixer is not told), and an initial offset.
base: helix
samples: 1000
seed: 2025
params: bounded
pairs:
  - [ta_smrc, ga_stsmc]
  - [smc, smc]
  - [pid, pid]
success: {pos_max: 0.1, att_max_deg: 5.0}
set:
  constants: {r: 1.0, w: 0.5, h: 0.2, kv: 1.0, kw: 1.0, fv: 1.0, fw: 1.0}
  disturbance.acceleration: [kv*0.5*sin(fv*0.5*t), kv*0.5*cos(fv*0.3*t + pi/4), kv*0.2]
  disturbance.angular_acceleration: [kw*(0.2 + 0.2*sin(fw*t)), kw*(0.15 + 0.1*sin(fw*t)), kw*0.1*sin(fw*t)]
  wind.drag_coefficient: 0.2
vary:
  vehicle.mass_scale: {uniform: [0.8, 1.2]}
  vehicle.inertia_scale: {uniform: [0.7, 1.3], size: 3}
  vehicle.thrust_coefficient_scale: {uniform: [0.9, 1.1]}
  vehicle.moment_coefficient_scale: {uniform: [0.9, 1.1]}
  vehicle.arm_length_scale: {uniform: [0.95, 1.05]}
  constants.kv: {uniform: [0.0, 2.0]}
  constants.kw: {uniform: [0.0, 2.0]}
  constants.fv: {uniform: [0.5, 1.5]}
  constants.fw: {uniform: [0.5, 1.5]}
  wind.velocity: {normal: [0.0, 0.6], size: 3}
  odometry_noise.position: {uniform: [0.0, 0.003]}
  odometry_noise.velocity: {uniform: [0.0, 0.01]}
  odometry_noise.attitude: {uniform: [0.0, 0.002]}
  odometry_noise.angular_velocity: {uniform: [0.0, 0.01]}
  faults: {choice: [[], [], [], [], [], [], [], [], [], [{rotor: 1, time: 5.0, efficiency: 0.5}]]}
  initial_state.position: {normal: [0.0, 0.05], size: 3}
  initial_state.attitude: {normal: [0.0, 0.02], size: 3}
