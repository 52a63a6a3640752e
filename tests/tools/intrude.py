"""A foreign participant on a run's domain: an ordinary rclpy node, not one of the run's, that publishes
bad messages on the run's lockstep topics while it flies: values NaN, 1e300, steps out of sequence (one to
three ahead of the state it last heard, and step 0 again), negative stamps, in turn, every 5 ms, until the
run's /lockstep/status says it ended (or for --seconds). Its messages are built with rclpy's own message
classes and serialisation, as anybody's node would.

    python tests/tools/intrude.py OUT.json [--topics state,aero_loads,...] [--seconds S]

Prints 'intruding' once its publishers exist; writes {topic: messages sent} to OUT.json at the end.
"""
import argparse
import json
import math
import time

import rclpy
from rclpy.node import Node
from rocket_msgs.msg import RunStatus

from rocket_core.ros.participant import msg_class
from rocket_core.ros.qos import topic_profile
from rocket_bringup.foreign_count import LOCKSTEP_KEYS as LOCKSTEP
from rocket_core.schedule import TOPICS

KINDS = ("nan", "huge", "ahead", "again", "negative_stamp")


def bad_message(cls, kind: str, step: int, dt: float = 0.01):
    msg = cls()
    k = {"ahead": step + 1 + step % 3, "again": 0}.get(kind, step + 1)
    msg.step = k
    msg.header.stamp.sec, msg.header.stamp.nanosec = (-5, 0) if kind == "negative_stamp" else divmod(
        round(k * dt * 1e9), 1_000_000_000)
    if hasattr(msg, "participant"):
        msg.participant = "recorder" if kind != "nan" else "virtual_sensor"
    value = {"nan": math.nan, "huge": 1e300}.get(kind, 1.0)
    for name, t in zip(cls.get_fields_and_field_types(), cls.SLOT_TYPES):
        if getattr(t, "typename", None) == "double":
            setattr(msg, name, value)
        elif getattr(getattr(t, "value_type", None), "typename", None) == "double" and hasattr(t, "size"):
            setattr(msg, name, [value] * t.size)
    return msg


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--topics", default=",".join(LOCKSTEP))
    ap.add_argument("--seconds", type=float, default=120.0)
    args = ap.parse_args()
    keys = args.topics.split(",")
    rclpy.init()
    node = Node("intruder")
    pubs = {k: node.create_publisher(msg_class(TOPICS[k].type), TOPICS[k].name, topic_profile(k)) for k in keys}
    sent = {TOPICS[k].name: 0 for k in keys}
    heard = {"step": 0, "ended": False}

    def on_state(msg):
        heard["step"] = msg.step

    def on_status(msg):
        heard["ended"] |= msg.status in (RunStatus.FINISHED, RunStatus.ABORTED)
    node.create_subscription(msg_class(TOPICS["state"].type), TOPICS["state"].name, on_state, topic_profile("state"))
    node.create_subscription(RunStatus, TOPICS["status"].name, on_status, topic_profile("status"))
    print("intruding", flush=True)
    t_end = time.monotonic() + args.seconds
    i = 0
    try:
        while time.monotonic() < t_end and not heard["ended"]:
            rclpy.spin_once(node, timeout_sec=0.005)
            if heard["step"] == 0:
                continue          # the run has not started: nothing to disturb yet
            k = keys[i % len(keys)]
            kind = KINDS[(i // len(keys)) % len(KINDS)]
            pubs[k].publish(bad_message(msg_class(TOPICS[k].type), kind, heard["step"]))
            sent[TOPICS[k].name] += 1
            i += 1
    finally:
        with open(args.out, "w") as f:
            json.dump(sent, f)
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    main()
