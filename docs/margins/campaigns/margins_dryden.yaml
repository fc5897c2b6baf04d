name: margins_dryden
description: 'margin search on the helix: Dryden turbulence, wind at 20 ft (light
  7.7, moderate 15.4, severe 23.2; drag 0.3 N s/m), levels 0, 7.7, 11.6, 15.4, 19.3,
  23.2, 30.9, 38.6 m/s'
bases:
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    wind.drag_coefficient: 0.3
    wind.dryden:
      w20: 0.0
      airspeed: 5.0
      seed: 0
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    wind.drag_coefficient: 0.3
    wind.dryden:
      w20: 7.7
      airspeed: 5.0
      seed: 0
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    wind.drag_coefficient: 0.3
    wind.dryden:
      w20: 11.6
      airspeed: 5.0
      seed: 0
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    wind.drag_coefficient: 0.3
    wind.dryden:
      w20: 15.4
      airspeed: 5.0
      seed: 0
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    wind.drag_coefficient: 0.3
    wind.dryden:
      w20: 19.3
      airspeed: 5.0
      seed: 0
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    wind.drag_coefficient: 0.3
    wind.dryden:
      w20: 23.2
      airspeed: 5.0
      seed: 0
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    wind.drag_coefficient: 0.3
    wind.dryden:
      w20: 30.9
      airspeed: 5.0
      seed: 0
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    wind.drag_coefficient: 0.3
    wind.dryden:
      w20: 38.6
      airspeed: 5.0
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
