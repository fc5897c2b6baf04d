# Overlay: the command filter feeds the yaw setpoint's rate forward (estimated from consecutive
# setpoints), so the filter does not lag the trajectory's yaw (2 zeta / wn x the yaw rate
# without it). Beyond the paper; why and what it buys: docs/controllers.md ("The command
# filter's lag"). `--params settling+yaw_feedforward`; every tuned overlay sets the same.
/**/attitude_node:
  ros__parameters:
    command_filter:
      rate_feedforward: [0.0, 0.0, 1.0]   # roll, pitch, yaw; paper: [0, 0, 0]
