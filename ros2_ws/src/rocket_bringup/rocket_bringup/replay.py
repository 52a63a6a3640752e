"""Replay a recorded run: republish every topic of an MCAP file in log-time order.

``rocket-twin replay FILE.mcap [--rate R]`` publishes the recorded CDR bytes unchanged
(including ``/clock``, so subscribers with ``use_sim_time`` follow the recorded sim clock),
paced at R times the recorded sim time (R = 0: as fast as the subscribers take them).
Publishers use the recorded QoS (reliable, transient local for latched topics).
"""
from __future__ import annotations

import time
from pathlib import Path

import rclpy
from mcap.reader import make_reader
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from rocket_core.ros.participant import msg_class


def _qos(meta: dict) -> QoSProfile:
    text = meta.get("offered_qos_profiles", "")
    durable = "transient_local" in text
    best_effort = "best_effort" in text and "reliable" not in text
    return QoSProfile(depth=100, reliability=ReliabilityPolicy.BEST_EFFORT if best_effort
                      else ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL if durable else DurabilityPolicy.VOLATILE)


def replay(path: Path, rate: float = 1.0, wait_subscribers_s: float = 5.0) -> int:
    """Republish `path`; returns the number of messages published."""
    rclpy.init()
    node = Node("replay")
    n = 0
    try:
        with open(path, "rb") as f:
            reader = make_reader(f)
            summary = reader.get_summary()
            pubs = {}
            for cid, ch in summary.channels.items():
                schema = summary.schemas[ch.schema_id]
                pubs[cid] = node.create_publisher(msg_class(schema.name), ch.topic, _qos(ch.metadata))
            # let discovery match the subscribers: until the first one matches (then a moment for the
            # others), at most wait_subscribers_s
            t_end = time.monotonic() + wait_subscribers_s
            while time.monotonic() < t_end and not any(p.get_subscription_count() for p in pubs.values()):
                time.sleep(0.05)
            time.sleep(min(0.5, max(t_end - time.monotonic(), 0.0)))
            t_wall0 = time.monotonic()
            t_log0 = None
            for _, channel, message in reader.iter_messages(log_time_order=True):
                if t_log0 is None:
                    t_log0 = message.log_time
                if rate > 0:
                    due = t_wall0 + (message.log_time - t_log0) * 1e-9 / rate
                    delay = due - time.monotonic()
                    if delay > 0:
                        time.sleep(delay)
                pubs[channel.id].publish(message.data)
                n += 1
        time.sleep(0.5)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return n
