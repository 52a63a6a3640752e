"""Shared ROS-free pieces of the rocket twin: config schema, frames, Earth, schedule, load models, results; plus the thin ROS glue in rocket_core.ros."""
