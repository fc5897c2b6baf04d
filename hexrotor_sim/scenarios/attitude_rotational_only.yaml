# Paper §4.3 on its section model: the attitude loop on the rotational dynamics alone: eq. 6 with R ~ I, position held.
# Everything but the name, the description and plant.model is attitude.yaml's (test_section_models checks it).
name: attitude_rotational_only
description: Paper §4.3 scenario on the section model rotational_only (hexrotor_sim/section_models.py).
duration: 10.0                     # s
reference:
  kind: attitude
  attitude: [pi/6, pi/6, pi/6]     # roll, pitch, yaw, rad
  thrust: tilt_compensated
disturbance:
  angular_acceleration: [ln(1 + t), ln(1 + t), ln(1 + 2*t)]  # d_w, rad/s^2, body
plant:
  model: rotational_only
metrics:
  transient: 2.0
