name: margins_inertia
description: 'margin search on the helix: inertia error (four sign patterns over the
  axes), levels 0, 0.15, 0.3, 0.45, 0.6, 0.7, 0.8, 0.88 fraction'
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
    - 1.15
    - 1.15
    - 1.15
- scenario: helix
  samples: 10
  seed_index: 10
  set:
    vehicle.inertia_scale:
    - 0.85
    - 0.85
    - 0.85
- scenario: helix
  samples: 10
  seed_index: 20
  set:
    vehicle.inertia_scale:
    - 1.15
    - 0.85
    - 1.15
- scenario: helix
  samples: 10
  seed_index: 30
  set:
    vehicle.inertia_scale:
    - 0.85
    - 1.15
    - 0.85
- scenario: helix
  samples: 10
  seed_index: 0
  set:
    vehicle.inertia_scale:
    - 1.3
    - 1.3
    - 1.3
- scenario: helix
  samples: 10
  seed_index: 10
  set:
    vehicle.inertia_scale:
    - 0.7
    - 0.7
    - 0.7
- scenario: helix
  samples: 10
  seed_index: 20
  set:
    vehicle.inertia_scale:
    - 1.3
    - 0.7
    - 1.3
- scenario: helix
  samples: 10
  seed_index: 30
  set:
    vehicle.inertia_scale:
    - 0.7
    - 1.3
    - 0.7
- scenario: helix
  samples: 10
  seed_index: 0
  set:
    vehicle.inertia_scale:
    - 1.45
    - 1.45
    - 1.45
- scenario: helix
  samples: 10
  seed_index: 10
  set:
    vehicle.inertia_scale:
    - 0.55
    - 0.55
    - 0.55
- scenario: helix
  samples: 10
  seed_index: 20
  set:
    vehicle.inertia_scale:
    - 1.45
    - 0.55
    - 1.45
- scenario: helix
  samples: 10
  seed_index: 30
  set:
    vehicle.inertia_scale:
    - 0.55
    - 1.45
    - 0.55
- scenario: helix
  samples: 10
  seed_index: 0
  set:
    vehicle.inertia_scale:
    - 1.6
    - 1.6
    - 1.6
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
    - 1.6
    - 0.4
    - 1.6
- scenario: helix
  samples: 10
  seed_index: 30
  set:
    vehicle.inertia_scale:
    - 0.4
    - 1.6
    - 0.4
- scenario: helix
  samples: 10
  seed_index: 0
  set:
    vehicle.inertia_scale:
    - 1.7
    - 1.7
    - 1.7
- scenario: helix
  samples: 10
  seed_index: 10
  set:
    vehicle.inertia_scale:
    - 0.30000000000000004
    - 0.30000000000000004
    - 0.30000000000000004
- scenario: helix
  samples: 10
  seed_index: 20
  set:
    vehicle.inertia_scale:
    - 1.7
    - 0.30000000000000004
    - 1.7
- scenario: helix
  samples: 10
  seed_index: 30
  set:
    vehicle.inertia_scale:
    - 0.30000000000000004
    - 1.7
    - 0.30000000000000004
- scenario: helix
  samples: 10
  seed_index: 0
  set:
    vehicle.inertia_scale:
    - 1.8
    - 1.8
    - 1.8
- scenario: helix
  samples: 10
  seed_index: 10
  set:
    vehicle.inertia_scale:
    - 0.19999999999999996
    - 0.19999999999999996
    - 0.19999999999999996
- scenario: helix
  samples: 10
  seed_index: 20
  set:
    vehicle.inertia_scale:
    - 1.8
    - 0.19999999999999996
    - 1.8
- scenario: helix
  samples: 10
  seed_index: 30
  set:
    vehicle.inertia_scale:
    - 0.19999999999999996
    - 1.8
    - 0.19999999999999996
- scenario: helix
  samples: 10
  seed_index: 0
  set:
    vehicle.inertia_scale:
    - 1.88
    - 1.88
    - 1.88
- scenario: helix
  samples: 10
  seed_index: 10
  set:
    vehicle.inertia_scale:
    - 0.12
    - 0.12
    - 0.12
- scenario: helix
  samples: 10
  seed_index: 20
  set:
    vehicle.inertia_scale:
    - 1.88
    - 0.12
    - 1.88
- scenario: helix
  samples: 10
  seed_index: 30
  set:
    vehicle.inertia_scale:
    - 0.12
    - 1.88
    - 0.12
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
