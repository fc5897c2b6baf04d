"""hexrotor_sim: the truthful plant (``plant``), scenarios (``scenarios``) and metrics.

Nothing in this package imports ROS or :mod:`hexrotor_control`.
"""
