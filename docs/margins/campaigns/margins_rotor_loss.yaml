name: margins_rotor_loss
description: 'margin search on the helix: thrust lost by one rotor from 3-6 s (not
  told to the mixer), levels 0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8 fraction'
bases:
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    faults:
    - rotor: 1
      time: 4.0
      efficiency: 1.0
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    faults:
    - rotor: 1
      time: 4.0
      efficiency: 0.8
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    faults:
    - rotor: 1
      time: 4.0
      efficiency: 0.7
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    faults:
    - rotor: 1
      time: 4.0
      efficiency: 0.6
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    faults:
    - rotor: 1
      time: 4.0
      efficiency: 0.5
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    faults:
    - rotor: 1
      time: 4.0
      efficiency: 0.4
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    faults:
    - rotor: 1
      time: 4.0
      efficiency: 0.3
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    faults:
    - rotor: 1
      time: 4.0
      efficiency: 0.2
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
  faults.0.rotor:
    choice:
    - 1
    - 2
    - 3
    - 4
    - 5
    - 6
  faults.0.time:
    uniform:
    - 3.0
    - 6.0
batch_size: 96
mix_bases: true
