name: margins_inertia
description: 'margin search on the helix: inertia error: each axis times or over 1
  + level, levels 0, 0.25, 0.5, 1, 1.5, 2, 3, 4 fraction'
bases:
- scenario: helix
  samples: 10
  seed_index: 0
  set:
    vehicle.inertia_scale:
    - 1.0
    - 1.0
    - 1.0
- scenario: helix
  samples: 10
  seed_index: 10
  set:
    vehicle.inertia_scale:
    - 1.0
    - 1.0
    - 1.0
- scenario: helix
  samples: 10
  seed_index: 20
  set:
    vehicle.inertia_scale:
    - 1.0
    - 1.0
    - 1.0
- scenario: helix
  samples: 10
  seed_index: 30
  set:
    vehicle.inertia_scale:
    - 1.0
    - 1.0
    - 1.0
- scenario: helix
  samples: 10
  seed_index: 0
  set:
    vehicle.inertia_scale:
    - 1.25
    - 1.25
    - 1.25
- scenario: helix
  samples: 10
  seed_index: 10
  set:
    vehicle.inertia_scale:
    - 0.8
    - 0.8
    - 0.8
- scenario: helix
  samples: 10
  seed_index: 20
  set:
    vehicle.inertia_scale:
    - 1.25
    - 0.8
    - 1.25
- scenario: helix
  samples: 10
  seed_index: 30
  set:
    vehicle.inertia_scale:
    - 0.8
    - 1.25
    - 0.8
- scenario: helix
  samples: 10
  seed_index: 0
  set:
    vehicle.inertia_scale:
    - 1.5
    - 1.5
    - 1.5
- scenario: helix
  samples: 10
  seed_index: 10
  set:
    vehicle.inertia_scale:
    - 0.666666667
    - 0.666666667
    - 0.666666667
- scenario: helix
  samples: 10
  seed_index: 20
  set:
    vehicle.inertia_scale:
    - 1.5
    - 0.666666667
    - 1.5
- scenario: helix
  samples: 10
  seed_index: 30
  set:
    vehicle.inertia_scale:
    - 0.666666667
    - 1.5
    - 0.666666667
- scenario: helix
  samples: 10
  seed_index: 0
  set:
    vehicle.inertia_scale:
    - 2.0
    - 2.0
    - 2.0
- scenario: helix
  samples: 10
  seed_index: 10
  set:
    vehicle.inertia_scale:
    - 0.5
    - 0.5
    - 0.5
- scenario: helix
  samples: 10
  seed_index: 20
  set:
    vehicle.inertia_scale:
    - 2.0
    - 0.5
    - 2.0
- scenario: helix
  samples: 10
  seed_index: 30
  set:
    vehicle.inertia_scale:
    - 0.5
    - 2.0
    - 0.5
- scenario: helix
  samples: 10
  seed_index: 0
  set:
    vehicle.inertia_scale:
    - 2.5
    - 2.5
    - 2.5
- scenario: helix
  samples: 10
  seed_index: 10
  set:
    vehicle.inertia_scale:
    - 0.4
    - 0.4
    - 0.4
- scenario: helix
  samples: 10
  seed_index: 20
  set:
    vehicle.inertia_scale:
    - 2.5
    - 0.4
    - 2.5
- scenario: helix
  samples: 10
  seed_index: 30
  set:
    vehicle.inertia_scale:
    - 0.4
    - 2.5
    - 0.4
- scenario: helix
  samples: 10
  seed_index: 0
  set:
    vehicle.inertia_scale:
    - 3.0
    - 3.0
    - 3.0
- scenario: helix
  samples: 10
  seed_index: 10
  set:
    vehicle.inertia_scale:
    - 0.333333333
    - 0.333333333
    - 0.333333333
- scenario: helix
  samples: 10
  seed_index: 20
  set:
    vehicle.inertia_scale:
    - 3.0
    - 0.333333333
    - 3.0
- scenario: helix
  samples: 10
  seed_index: 30
  set:
    vehicle.inertia_scale:
    - 0.333333333
    - 3.0
    - 0.333333333
- scenario: helix
  samples: 10
  seed_index: 0
  set:
    vehicle.inertia_scale:
    - 4.0
    - 4.0
    - 4.0
- scenario: helix
  samples: 10
  seed_index: 10
  set:
    vehicle.inertia_scale:
    - 0.25
    - 0.25
    - 0.25
- scenario: helix
  samples: 10
  seed_index: 20
  set:
    vehicle.inertia_scale:
    - 4.0
    - 0.25
    - 4.0
- scenario: helix
  samples: 10
  seed_index: 30
  set:
    vehicle.inertia_scale:
    - 0.25
    - 4.0
    - 0.25
- scenario: helix
  samples: 10
  seed_index: 0
  set:
    vehicle.inertia_scale:
    - 5.0
    - 5.0
    - 5.0
- scenario: helix
  samples: 10
  seed_index: 10
  set:
    vehicle.inertia_scale:
    - 0.2
    - 0.2
    - 0.2
- scenario: helix
  samples: 10
  seed_index: 20
  set:
    vehicle.inertia_scale:
    - 5.0
    - 0.2
    - 5.0
- scenario: helix
  samples: 10
  seed_index: 30
  set:
    vehicle.inertia_scale:
    - 0.2
    - 5.0
    - 0.2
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
