# Overlay (a reading to compare, not the paper's law): the attitude laws with R ~ I, the body
# rates standing for the Euler rates (de = omega - eta_d_dot, no Rdot omega, no R^-1 on the
# torque). All three attitude laws, so a comparison stays like for like. `--params paper+body_rates`;
# what it changes: docs/controllers.md ("The attitude kinematics").
/**/attitude_node:
  ros__parameters:
    ga_stsmc:
      kinematics: body_rates     # paper: euler_rates (eqs. 30-35)
    smc:
      kinematics: body_rates
    pid:
      kinematics: body_rates
