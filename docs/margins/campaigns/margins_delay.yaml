name: margins_delay
description: 'margin search on the helix: odometry delay at both controllers (ticks
  of 4 ms), levels 0, 8, 16, 24, 32, 40, 52, 68 ms'
bases:
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    message_faults: []
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    message_faults:
    - topic: odometry
      delay: 0.008
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    message_faults:
    - topic: odometry
      delay: 0.016
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    message_faults:
    - topic: odometry
      delay: 0.024
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    message_faults:
    - topic: odometry
      delay: 0.032
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    message_faults:
    - topic: odometry
      delay: 0.04
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    message_faults:
    - topic: odometry
      delay: 0.052
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    message_faults:
    - topic: odometry
      delay: 0.068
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
