# Paper §4.2 with the rotors' top speed removed (docs/results.md "what the paper's numbers need"):
# the plant's rotors reach 5000 rad/s (the nominal 220); fly it with both control nodes' rotor_speed_max: 5000
# so the mixer and the thrust limit do not clip either. Everything but the name, the description and vehicle is
# position.yaml's (test_section_models checks it).
name: position_rotors_unbounded
description: Paper §4.2 scenario with the rotor speed limit raised to 5000 rad/s (a model change, not the paper's vehicle).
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
vehicle:
  rotor_speed_max: 5000.0          # rad/s, schema's largest; the rotors still cannot reverse (min 0)
