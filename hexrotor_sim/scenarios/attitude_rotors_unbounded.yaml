# Paper §4.3 with the rotors' top speed removed (docs/results.md "what the paper's numbers need"):
# the plant's rotors reach 5000 rad/s (the nominal 220); fly it with both control nodes' rotor_speed_max: 5000
# so the mixer and the thrust limit do not clip either. Everything but the name, the description and vehicle is
# attitude.yaml's (test_section_models checks it).
name: attitude_rotors_unbounded
description: Paper §4.3 scenario with the rotor speed limit raised to 5000 rad/s (a model change, not the paper's vehicle).
duration: 10.0                     # s
reference:
  kind: attitude
  attitude: [pi/6, pi/6, pi/6]     # roll, pitch, yaw, rad
  thrust: tilt_compensated
disturbance:
  angular_acceleration: [ln(1 + t), ln(1 + t), ln(1 + 2*t)]  # d_w, rad/s^2, body
metrics:
  transient: 2.0
vehicle:
  rotor_speed_max: 5000.0          # rad/s, schema's largest; the rotors still cannot reverse (min 0)
