"""Thin rclpy nodes: messages in, a call into the core, messages out."""
