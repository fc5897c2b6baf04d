# Overlay on paper.yaml (pass both: --params-file paper.yaml --params-file bounded.yaml).
# Every Table-3 gain is kept. Only the width of the C1 blends that replace the fractional
# powers near zero changes, which bounds TA-SMRC's local gain so that the cascade over the
# Table-3 attitude loop and this airframe's torque authority stops limit-cycling
# between the tilt limits. Why and how much: docs/controllers.md ("Why the Table-3 run fails").
/**/position_node:
  ros__parameters:
    ta_smrc:
      singularity_eps: 2.0       # m   (paper set: 0.01, the smallest that is non-singular)
      reaching_eps: 5.0          # m/s (paper set: 0, the plain power sig(S)^(p/q))
