# Paper §4.2 on the truthful plant with eq. 2 read as printed: d_v is a force and the plant adds d_v / m.
# Everything but the name, the description and disturbance.divide_by_mass is position.yaml's (test_readings checks it).
name: position_dv_force
description: Paper §4.2 scenario on the truthful plant, d_v read as a force (eq. 2 as printed, the plant adds d_v / m).
duration: 10.0                     # s
reference:
  kind: position
  position:                        # m, world ENU
    - 2*exp(-0.1*t) + cos(t)
    - 5*exp(-0.1*t) + sin(t)
    - exp(-0.1*t) - 0.5*sin(2*t)
  yaw: 0                           # rad
disturbance:
  acceleration: [1.5*sin(t), sin(t), 2*cos(t)]            # d_v, world: N here (divide_by_mass)
  angular_acceleration: [ln(1 + t), ln(1 + t), ln(1 + 2*t)]  # d_w, rad/s^2, body
  divide_by_mass: true                                      # eq. 2 as printed: d_v is a force, N
metrics:
  transient: 2.0                   # s, excluded from max/RMS error
