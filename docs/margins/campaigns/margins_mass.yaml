name: margins_mass
description: 'margin search on the helix: mass error (half the samples heavier, half
  lighter), levels 0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7 fraction'
bases:
- scenario: helix
  samples: 20
  seed_index: 0
  set:
    vehicle.mass_scale: 1.0
- scenario: helix
  samples: 20
  seed_index: 20
  set:
    vehicle.mass_scale: 1.0
- scenario: helix
  samples: 20
  seed_index: 0
  set:
    vehicle.mass_scale: 1.1
- scenario: helix
  samples: 20
  seed_index: 20
  set:
    vehicle.mass_scale: 0.9
- scenario: helix
  samples: 20
  seed_index: 0
  set:
    vehicle.mass_scale: 1.2
- scenario: helix
  samples: 20
  seed_index: 20
  set:
    vehicle.mass_scale: 0.8
- scenario: helix
  samples: 20
  seed_index: 0
  set:
    vehicle.mass_scale: 1.3
- scenario: helix
  samples: 20
  seed_index: 20
  set:
    vehicle.mass_scale: 0.7
- scenario: helix
  samples: 20
  seed_index: 0
  set:
    vehicle.mass_scale: 1.4
- scenario: helix
  samples: 20
  seed_index: 20
  set:
    vehicle.mass_scale: 0.6
- scenario: helix
  samples: 20
  seed_index: 0
  set:
    vehicle.mass_scale: 1.5
- scenario: helix
  samples: 20
  seed_index: 20
  set:
    vehicle.mass_scale: 0.5
- scenario: helix
  samples: 20
  seed_index: 0
  set:
    vehicle.mass_scale: 1.6
- scenario: helix
  samples: 20
  seed_index: 20
  set:
    vehicle.mass_scale: 0.4
- scenario: helix
  samples: 20
  seed_index: 0
  set:
    vehicle.mass_scale: 1.7
- scenario: helix
  samples: 20
  seed_index: 20
  set:
    vehicle.mass_scale: 0.30000000000000004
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
