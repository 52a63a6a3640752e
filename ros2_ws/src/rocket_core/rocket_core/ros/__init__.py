"""ROS glue shared by every node: QoS profiles, message conversions, the lockstep participant.

This subpackage is the only part of rocket_core that imports rclpy; no model imports it.
"""
