# Overlay on paper.yaml + bounded.yaml (preset `settling`): the laws_17 options beyond the
# paper, at their recommended settings; every gain stays as in `bounded`.
# Why and what each buys: docs/controllers.md ("Adaptation that settles").
/**/attitude_node:
  ros__parameters:
    ga_stsmc:
      adaptation: shtessel2012   # Shtessel, Taleb & Plestan 2012: k1 falls once |s| < mu (paper: monotone eq. 36)
      integral_form: standard    # dv/dt = -k2 sgn(s), as Shtessel et al. write it (needed when k2 falls)
      noise_gain: 3.0            # mu = delta + 3 sigma_s, sigma_s estimated online from the increments of s
      noise_window: 1.0          # s
/**/position_node:
  ros__parameters:
    governor:
      enabled: true              # the reference starts at the vehicle's state and joins the scenario's (paper: off)
