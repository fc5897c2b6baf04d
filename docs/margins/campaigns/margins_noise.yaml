name: margins_noise
description: 'margin search on the helix: odometry noise, multiples of 1 cm, 2 cm/s,
  0.2 deg, 0.01 rad/s, levels 0, 0.5, 1, 1.5, 2, 2.5, 3, 4 x'
bases:
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    odometry_noise:
      position: 0.0
      velocity: 0.0
      attitude: 0.0
      angular_velocity: 0.0
      seed: 0
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    odometry_noise:
      position: 0.005
      velocity: 0.01
      attitude: 0.00175
      angular_velocity: 0.005
      seed: 0
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    odometry_noise:
      position: 0.01
      velocity: 0.02
      attitude: 0.0035
      angular_velocity: 0.01
      seed: 0
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    odometry_noise:
      position: 0.015
      velocity: 0.03
      attitude: 0.00525
      angular_velocity: 0.015
      seed: 0
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    odometry_noise:
      position: 0.02
      velocity: 0.04
      attitude: 0.007
      angular_velocity: 0.02
      seed: 0
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    odometry_noise:
      position: 0.025
      velocity: 0.05
      attitude: 0.00875
      angular_velocity: 0.025
      seed: 0
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    odometry_noise:
      position: 0.03
      velocity: 0.06
      attitude: 0.0105
      angular_velocity: 0.03
      seed: 0
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    odometry_noise:
      position: 0.04
      velocity: 0.08
      attitude: 0.014
      angular_velocity: 0.04
      seed: 0
seed: 11
pairs:
- - ta_smrc
  - ga_stsmc
- - smc
  - smc
- - pid
  - pid
success:
  pos_max: 0.1
  att_max_deg: 5.0
set:
  constants.ux: 1.0
  constants.uy: 0.0
  constants.uz: 0.0
  constants.t0: 4.0
vary:
  initial_state.position:
    normal:
    - 0.0
    - 0.05
    size: 3
  initial_state.velocity:
    normal:
    - 0.0
    - 0.1
    size: 3
  initial_state.attitude:
    normal:
    - 0.0
    - 0.02
    size: 3
  constants.ux:
    normal:
    - 0.0
    - 1.0
  constants.uy:
    normal:
    - 0.0
    - 1.0
  constants.uz:
    normal:
    - 0.0
    - 1.0
  constants.t0:
    uniform:
    - 3.0
    - 6.0
batch_size: 96
mix_bases: true
