# Paper Table 3 gains, as printed, for both loops; baselines as stated in docs/controllers.md.
# Standard ROS 2 parameter file: ros2 run hexrotor_control position_node --ros-args --params-file paper.yaml
# Keys match the nodes under any namespace (/**/position_node); rates are shared by all nodes.
/**:
  ros__parameters:
    position_rate: 50.0          # Hz
    attitude_rate: 250.0         # Hz
/**/position_node:
  ros__parameters:
    controller: ta_smrc          # ta_smrc | smc | pid
    ta_smrc:
      c1: [4.0, 4.0, 5.0]        # 1/s
      c2: [4.0, 5.0, 1.0]
      p: 3
      q: 5
      a: [6.0, 3.0, 2.0]
      k: 2.0                     # 1/s, adaptive gain of d_hat
      adaptation: gradient       # eq. 20 read as d_hat_dot = k S (sign: k sgn(S), the other reading)
      leakage: 0.0               # 1/s (paper: none)
      d_hat_max: 10.0            # m/s^2
      singularity_eps: 0.01      # m
    smc:
      lam: [4.0, 4.0, 5.0]       # 1/s (= c1)
      ks: [6.0, 3.0, 2.0]        # 1/s (= a)
      K: [2.5, 2.5, 2.5]         # m/s^2
      boundary: 0.05             # m/s
    pid:
      kp: [4.0, 4.0, 6.0]        # 1/s^2
      ki: [1.0, 1.0, 2.0]        # 1/s^3
      kd: [4.0, 4.0, 5.0]        # 1/s
      integral_max: 2.0          # m s
    limits:
      tilt_max_deg: 35.0         # deg
      thrust_min_ratio: 0.1      # of the weight
      thrust_max_ratio: 0.85     # of the rotors' maximum
/**/attitude_node:
  ros__parameters:
    controller: ga_stsmc         # ga_stsmc | smc | pid
    reallocate: true
    ga_stsmc:
      c3: [5.0, 5.0, 7.0]        # 1/s
      k1_init: 2.0
      k2_init: 5.0
      gamma1: 4.0
      gamma2: 6.0
      delta: 0.01                # rad/s (not in the paper)
      k1_max: 1000.0
      k2_max: 1000000.0
      k2_margin: 1.05
      integral_form: paper
      kinematics: euler_rates    # R(eta) of eq. 6 in the law, as eqs. 30-35 print it (body_rates: R ~ I)
      adaptive_gains: per_axis   # scalar: one k1, k2 on ||s|| (the proof's form, eqs. 54-56)
    smc:
      c: [5.0, 5.0, 7.0]         # 1/s (= c3)
      ks: [5.0, 5.0, 5.0]        # 1/s
      K: [4.0, 4.0, 4.0]         # rad/s^2
      boundary: 0.05             # rad/s
      kinematics: euler_rates    # as GA-STSMC's: the comparison flies the same kinematics
    pid:
      kp: [25.0, 25.0, 49.0]     # 1/s^2
      ki: [10.0, 10.0, 10.0]     # 1/s^3
      kd: [10.0, 10.0, 14.0]     # 1/s
      integral_max: 1.0          # rad s
      kinematics: euler_rates
    command_filter:
      natural_frequency: 30.0    # rad/s
      damping: 1.0
