# Paper §4.3 on its section model (eq. 6 with R ~ I) with the step read as 6 deg per axis.
# Everything but the name, the description and reference.attitude is attitude_rotational_only.yaml's (test_readings checks it).
name: attitude_rotational_only_6deg
description: Paper §4.3 scenario on the section model rotational_only, the step read as 6 deg per axis.
duration: 10.0                     # s
reference:
  kind: attitude
  attitude: [pi/30, pi/30, pi/30]  # roll, pitch, yaw, rad: 6 deg each
  thrust: tilt_compensated
disturbance:
  angular_acceleration: [ln(1 + t), ln(1 + t), ln(1 + 2*t)]  # d_w, rad/s^2, body
plant:
  model: rotational_only
metrics:
  transient: 2.0
