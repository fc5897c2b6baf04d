# Paper §4.2 on its section model: the position loop over an ideal attitude: the setpoint the position loop sends (attitude + thrust, 50 Hz ZOH) reaches a point mass.
# Everything but the name, the description and plant.model is position.yaml's (test_section_models checks it).
name: position_point_mass
description: Paper §4.2 scenario on the section model point_mass_ideal_attitude (hexrotor_sim/section_models.py).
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
plant:
  model: point_mass_ideal_attitude
metrics:
  transient: 2.0                   # s, excluded from max/RMS error
