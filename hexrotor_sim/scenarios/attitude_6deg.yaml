# Paper §4.3 with the other reading of its step: "eta_d = 6 6 6" as 6 deg per axis (the text keeps pi elsewhere).
# Everything but the name, the description and reference.attitude is attitude.yaml's (test_readings checks it).
name: attitude_6deg
description: Paper attitude scenario (§4.3) with the step read as 6 deg per axis.
duration: 10.0                     # s
reference:
  kind: attitude
  attitude: [pi/30, pi/30, pi/30]  # roll, pitch, yaw, rad: 6 deg each
  thrust: tilt_compensated
disturbance:
  angular_acceleration: [ln(1 + t), ln(1 + t), ln(1 + 2*t)]  # d_w, rad/s^2, body
metrics:
  transient: 2.0
