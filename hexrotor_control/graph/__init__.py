"""The ROS 2 graph and its transport: nodes, QoS, messages and CDR, parameter declaration, input checks, lockstep, timing, the bag writer."""
