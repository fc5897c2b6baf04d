# Robustness case beyond the paper: Helix with 10 % of the odometry samples lost and the rest 20 ms late at both controllers.
# Everything else as in helix.yaml (reference, disturbances). Needs the node graph (message faults act on topics).
name: helix_lossy_odometry
description: 'Helix with 10 % of the odometry samples lost and the rest 20 ms late at both controllers.'
duration: 10.0
constants:
  r: 1.0
  w: 0.5
  h: 0.2
reference:
  kind: position
  position:
  - r*sin(w*t)
  - r*(1 - cos(w*t))
  - h*t
  yaw: 0
disturbance:
  acceleration:
  - 0.5*sin(0.5*t)
  - 0.5*cos(0.3*t + pi/4)
  - 0.2
  angular_acceleration:
  - 0.2 + 0.2*sin(t)
  - 0.15 + 0.1*sin(t)
  - 0.1*sin(t)
metrics:
  transient: 2.0
message_faults:
- topic: odometry
  drop: 0.1
  delay: 0.02
  seed: 7
