"""hexrotor_control: the control laws, the ROS-free runner, the ROS 2 node graph and the tools, one sub-package per layer.

``laws`` (no ROS) <- ``runner`` (no ROS) and ``graph`` (rclpy) <- ``tools``; see ``docs/architecture.md``.
"""
