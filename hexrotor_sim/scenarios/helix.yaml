# Paper §4.4: helical tracking. The paper does not give the helix; ours starts where the
# vehicle starts: [r sin(w t), r (1 - cos(w t)), h t], r = 1 m, w = 0.5 rad/s, h = 0.2 m/s.
name: helix
description: Paper helix scenario (§4.4), r = 1 m, 0.5 rad/s, climb 0.2 m/s.
duration: 10.0                     # s
constants: {r: 1.0, w: 0.5, h: 0.2}
reference:
  kind: position
  position: [r*sin(w*t), r*(1 - cos(w*t)), h*t]   # m, world ENU
  yaw: 0
disturbance:
  acceleration: [0.5*sin(0.5*t), 0.5*cos(0.3*t + pi/4), 0.2]        # d_v, m/s^2, world
  angular_acceleration: [0.2 + 0.2*sin(t), 0.15 + 0.1*sin(t), 0.1*sin(t)]  # d_w, rad/s^2, body
metrics:
  transient: 2.0
