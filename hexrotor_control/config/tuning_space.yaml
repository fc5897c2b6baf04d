# Search space of hexrotor-tune (docs/tuning.md): per law, the parameters tuned and their
# bounds. A law's group is tuned for the pairs that fly that law; a group that belongs to
# no law (command_filter, limits) would be tuned for every pair. Each entry is
#   name: {range: [lo, hi], log: true|false, axes: xy_z|xyz|all}   # axes: 3-vectors only (default xy_z: x and y share a value, z its own)
#   name: {choices: [a, b]}                                        # a string or a few values
#   name: {value: v}                                               # set, not tuned
# Every range must lie within the parameter's declared range (ParamSpec): hexrotor-tune
# refuses it otherwise. Roll and pitch (x and y) share a value: the airframe is symmetric.
preset: settling       # the overlay is layered on this preset: paper + bounded + shtessel + governor + tuned/<pair> (params.TUNED_BASE)
campaign: train        # the training campaign (hexrotor_sim/campaigns/train.yaml)
position_node:
  governor:              # not a law's group: tuned for every pair (the reference governor is on in settling for all of them)
    accel_xy: {range: [0.5, 5.0]}
    velocity_gain: {range: [1.0, 10.0], log: true}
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
  command_filter:        # not a law's group: tuned for every pair
    natural_frequency: {range: [10.0, 40.0]}
    damping: {range: [0.5, 1.0]}                     # below 1 the filter lags less (2 zeta / wn on a ramp) for the same roll-off
    rate_feedforward: {value: [0.0, 0.0, 1.0]}       # yaw's setpoint is the trajectory's own: its rate fed forward, no lag (docs/controllers.md)
  ga_stsmc:              # settling's adaptation (shtessel2012, docs/controllers.md): k1_min, not k1_init, is the gain in calm flight
    c3: {range: [3.0, 40.0], log: true}
    k1_min: {range: [0.5, 30.0], log: true}
    shtessel_rate: {range: [0.5, 40.0], log: true}
    shtessel_epsilon: {range: [0.5, 20.0], log: true}
    noise_gain: {range: [1.0, 6.0]}
    linear_gain: {range: [0.0, 20.0]}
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
