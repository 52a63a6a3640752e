"""Virtual sensors: IMU, GNSS and ground truth on standard messages."""
