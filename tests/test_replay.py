"""Replay: a recorded file republished over DDS reaches a subscriber in another process."""
import os
import subprocess
import sys
import time

import pytest

from rocket_bringup.mcap_io import BagWriter

pytestmark = pytest.mark.graph


def test_replay_republishes_every_message_to_a_subscriber(tmp_path):
    import rclpy
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from rclpy.serialization import serialize_message
    from sensor_msgs.msg import Imu
    w = BagWriter(tmp_path, "r")
    from rocket_core.ros.qos import profile, qos_yaml
    w.add_topic("/imu/data", "sensor_msgs/msg/Imu", qos_yaml(profile("sensor")))
    for k in range(200):
        m = Imu()
        m.header.stamp.sec, m.header.stamp.nanosec = divmod(k * 10_000_000, 1_000_000_000)
        m.angular_velocity.x = float(k)
        w.write("/imu/data", serialize_message(m))
    w.close()
    domain = 141
    ctx = rclpy.context.Context()
    rclpy.init(context=ctx, domain_id=domain)
    got = []
    try:
        node = rclpy.create_node("replay_probe", context=ctx)
        node.create_subscription(Imu, "/imu/data", lambda m: got.append(m.angular_velocity.x),
                                 QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE))
        env = dict(os.environ, ROS_DOMAIN_ID=str(domain))
        proc = subprocess.Popen([sys.executable, "-m", "rocket_bringup.cli", "replay", str(w.path), "--rate", "10"],
                                env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        ex = rclpy.executors.SingleThreadedExecutor(context=ctx)
        ex.add_node(node)
        t0 = time.monotonic()
        while len(got) < 200 and time.monotonic() - t0 < 30:
            ex.spin_once(timeout_sec=0.05)
        out, err = proc.communicate(timeout=30)
        assert proc.returncode == 0, err
        assert "replayed 200 messages" in out
    finally:
        rclpy.try_shutdown(context=ctx)
    assert got == [float(k) for k in range(200)]
