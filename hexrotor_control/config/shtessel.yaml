# Overlay (part of preset `settling` = paper + bounded + shtessel + governor): GA-STSMC's gain
# law beyond the paper at its recommended settings; no gain changes.
# Why and what it buys: docs/controllers.md ("Adaptation that settles").
/**/attitude_node:
  ros__parameters:
    ga_stsmc:
      adaptation: shtessel2012   # Shtessel, Taleb & Plestan 2012: k1 falls once |s| < mu (paper: monotone eq. 36)
      integral_form: standard    # dv/dt = -k2 sgn(s), as Shtessel et al. write it (needed when k2 falls)
      noise_gain: 3.0            # mu = delta + 3 sigma_s, sigma_s estimated online from the increments of s
      noise_window: 1.0          # s
