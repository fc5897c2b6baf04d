"""hexrotor_sim: the truthful plant (airframe, rigid-body dynamics, disturbances), scenarios, metrics and the ROS-free runner.

Nothing in this package imports ROS.
"""
