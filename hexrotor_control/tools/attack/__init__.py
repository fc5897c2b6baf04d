"""Intruders in the graph's domain (``hexrotor-attack``): valid-looking commands and malformed floods, and the attack table."""
