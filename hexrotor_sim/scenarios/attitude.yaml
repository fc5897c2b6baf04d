# Paper §4.3: attitude step to (pi/6, pi/6, pi/6) ("6 6 6" in the text), position loop off.
# Collective thrust is held at m g / (cos(phi_d) cos(theta_d)) of the setpoint, so height
# is roughly kept while the vehicle drifts sideways.
name: attitude
description: Paper attitude scenario (§4.3), held attitude setpoint, adaptive gains from k1=2, k2=5.
duration: 10.0                     # s
reference:
  kind: attitude
  attitude: [pi/6, pi/6, pi/6]     # roll, pitch, yaw, rad
  thrust: tilt_compensated
disturbance:
  angular_acceleration: [ln(1 + t), ln(1 + t), ln(1 + 2*t)]  # d_w, rad/s^2, body
metrics:
  transient: 2.0
