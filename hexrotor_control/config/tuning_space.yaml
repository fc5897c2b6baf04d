# Search space of hexrotor-tune (docs/tuning.md): per law, the parameters tuned and their
# bounds. A law's group is tuned for the pairs that fly that law; a group that belongs to
# no law (command_filter, limits) would be tuned for every pair. Each entry is
#   name: {range: [lo, hi], log: true|false, axes: xy_z|xyz|all}   # axes: 3-vectors only (default xy_z: x and y share a value, z its own)
#   name: {choices: [a, b]}                                        # a string or a few values
#   name: {value: v}                                               # set, not tuned
# Every range must lie within the parameter's declared range (ParamSpec): hexrotor-tune
# refuses it otherwise. Roll and pitch (x and y) share a value: the airframe is symmetric.
preset: bounded        # the overlay is layered on this preset: paper.yaml + bounded.yaml + tuned/<pair>.yaml
campaign: train        # the training campaign (hexrotor_sim/campaigns/train.yaml)
position_node:
  ta_smrc:
    c1: {range: [1.0, 12.0], log: true}
    c2: {range: [0.2, 12.0], log: true}
    a: {range: [0.5, 20.0], log: true}
    k: {range: [0.1, 20.0], log: true}
    singularity_eps: {range: [0.01, 5.0], log: true}
    reaching_eps: {range: [0.1, 20.0], log: true}
  smc:
    lam: {range: [0.5, 12.0], log: true}
    ks: {range: [0.5, 20.0], log: true}
    K: {range: [0.1, 10.0], log: true, axes: all}
    boundary: {range: [0.01, 2.0], log: true}
  pid:
    kp: {range: [0.5, 40.0], log: true}
    ki: {range: [0.01, 20.0], log: true}
    kd: {range: [0.5, 20.0], log: true}
attitude_node:
  ga_stsmc:
    c3: {range: [2.0, 60.0], log: true}
    k1_init: {range: [0.1, 30.0], log: true}
    k2_init: {range: [0.5, 1000.0], log: true}
    gamma1: {range: [0.01, 20.0], log: true}
    gamma2: {range: [0.01, 50.0], log: true}
    delta: {range: [0.001, 1.0], log: true}
  smc:
    c: {range: [2.0, 60.0], log: true}
    ks: {range: [0.5, 60.0], log: true}
    K: {range: [0.1, 50.0], log: true, axes: all}
    boundary: {range: [0.01, 2.0], log: true}
  pid:
    kp: {range: [5.0, 2000.0], log: true}
    ki: {range: [0.1, 500.0], log: true}
    kd: {range: [1.0, 100.0], log: true}
constraints:
  # the super-twisting condition the law itself refuses (ga_stsmc.py): a trial outside it is infeasible, not a crash
  attitude_node.ga_stsmc: ["k2_init > k1_init**2/4"]
