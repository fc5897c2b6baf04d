# Paper §4.1-4.2: position tracking under force and torque disturbances.
# Reading of the printed text "2 e 0.1 t + cos t 5 e 0.1 t + sin t e 0.1 t 0.5 sin 2 t":
# exponents restored as negative, the missing operator in z as minus (docs/scenarios.md).
name: position
description: Paper position scenario (§4.1-4.2), start at rest at the origin, level.
duration: 10.0                     # s
reference:
  kind: position
  position:                        # m, world ENU
    - 2*exp(-0.1*t) + cos(t)
    - 5*exp(-0.1*t) + sin(t)
    - exp(-0.1*t) - 0.5*sin(2*t)
  yaw: 0                           # rad
disturbance:
  acceleration: [1.5*sin(t), sin(t), 2*cos(t)]            # d_v, m/s^2, world
  angular_acceleration: [ln(1 + t), ln(1 + t), ln(1 + 2*t)]  # d_w, rad/s^2, body
metrics:
  transient: 2.0                   # s, excluded from max/RMS error
