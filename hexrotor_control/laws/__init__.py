"""The control laws (TA-SMRC, GA-STSMC, SMC, PID), attitude calculation, command filter, mixer, loops, references, failsafes, parameters.

Plain numpy (numba kernels on the hot path); no ROS import.
"""
