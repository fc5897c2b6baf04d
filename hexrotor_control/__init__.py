"""hexrotor_control: the control laws (TA-SMRC, GA-STSMC, SMC, PID), attitude calculation, command filter, mixer and loops.

The laws are plain numpy classes with no ROS import; the ROS nodes are thin wrappers.
"""
