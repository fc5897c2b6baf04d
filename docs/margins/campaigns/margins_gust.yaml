name: margins_gust
description: 'margin search on the helix: 1 s gust, d_v, levels 0, 0.25, 0.5, 0.75,
  1, 1.5, 2, 3 m/s^2'
bases:
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    constants.A: 0.0
    disturbance.acceleration:
    - 0.5*sin(0.5*t) + A*ux/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) -
      tanh((t - t0 - 1)/0.05))
    - 0.5*cos(0.3*t + pi/4) + A*uy/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05)
      - tanh((t - t0 - 1)/0.05))
    - 0.2 + A*uz/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) - tanh((t -
      t0 - 1)/0.05))
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    constants.A: 0.25
    disturbance.acceleration:
    - 0.5*sin(0.5*t) + A*ux/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) -
      tanh((t - t0 - 1)/0.05))
    - 0.5*cos(0.3*t + pi/4) + A*uy/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05)
      - tanh((t - t0 - 1)/0.05))
    - 0.2 + A*uz/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) - tanh((t -
      t0 - 1)/0.05))
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    constants.A: 0.5
    disturbance.acceleration:
    - 0.5*sin(0.5*t) + A*ux/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) -
      tanh((t - t0 - 1)/0.05))
    - 0.5*cos(0.3*t + pi/4) + A*uy/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05)
      - tanh((t - t0 - 1)/0.05))
    - 0.2 + A*uz/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) - tanh((t -
      t0 - 1)/0.05))
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    constants.A: 0.75
    disturbance.acceleration:
    - 0.5*sin(0.5*t) + A*ux/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) -
      tanh((t - t0 - 1)/0.05))
    - 0.5*cos(0.3*t + pi/4) + A*uy/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05)
      - tanh((t - t0 - 1)/0.05))
    - 0.2 + A*uz/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) - tanh((t -
      t0 - 1)/0.05))
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    constants.A: 1.0
    disturbance.acceleration:
    - 0.5*sin(0.5*t) + A*ux/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) -
      tanh((t - t0 - 1)/0.05))
    - 0.5*cos(0.3*t + pi/4) + A*uy/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05)
      - tanh((t - t0 - 1)/0.05))
    - 0.2 + A*uz/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) - tanh((t -
      t0 - 1)/0.05))
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    constants.A: 1.5
    disturbance.acceleration:
    - 0.5*sin(0.5*t) + A*ux/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) -
      tanh((t - t0 - 1)/0.05))
    - 0.5*cos(0.3*t + pi/4) + A*uy/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05)
      - tanh((t - t0 - 1)/0.05))
    - 0.2 + A*uz/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) - tanh((t -
      t0 - 1)/0.05))
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    constants.A: 2.0
    disturbance.acceleration:
    - 0.5*sin(0.5*t) + A*ux/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) -
      tanh((t - t0 - 1)/0.05))
    - 0.5*cos(0.3*t + pi/4) + A*uy/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05)
      - tanh((t - t0 - 1)/0.05))
    - 0.2 + A*uz/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) - tanh((t -
      t0 - 1)/0.05))
- scenario: helix
  samples: 40
  seed_index: 0
  set:
    constants.A: 3.0
    disturbance.acceleration:
    - 0.5*sin(0.5*t) + A*ux/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) -
      tanh((t - t0 - 1)/0.05))
    - 0.5*cos(0.3*t + pi/4) + A*uy/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05)
      - tanh((t - t0 - 1)/0.05))
    - 0.2 + A*uz/sqrt(ux**2 + uy**2 + uz**2)*0.5*(tanh((t - t0)/0.05) - tanh((t -
      t0 - 1)/0.05))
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
