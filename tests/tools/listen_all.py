"""A plain rclpy subscriber of every topic of the schedule, as a user's stack would be: ordinary
(not raw) subscriptions, so rclpy's own deserialisation reads each message. Keeps each message's
stamp and a few fields (the TF tree's transforms and the ground truth's pose by stamp), and writes a
JSON file when /lockstep/status says the run ended.

    python tests/tools/listen_all.py OUT.json      (ROS_DOMAIN_ID of the run; prints 'listening')
"""
import json
import sys
import time

import rclpy
from rclpy.node import Node

from rocket_core.ros.participant import msg_class
from rocket_core.ros.qos import topic_profile
from rocket_core.schedule import TOPICS


def main():
    out_path = sys.argv[1]
    rclpy.init()
    node = Node("listen_all")
    stamps = {t.name: [] for t in TOPICS.values()}
    seen = {}
    poses = {"tf": {}, "truth": {}, "static": [], "cg": {}}      # the TF tree against the ground truth

    def tf_row(t):
        r, q = t.transform.translation, t.transform.rotation
        return [t.header.frame_id, t.child_frame_id, r.x, r.y, r.z, q.x, q.y, q.z, q.w]
    done = {"at": None}
    closed = []

    def make_cb(key, name):
        def cb(msg):
            header = getattr(msg, "header", None)
            if hasattr(msg, "transforms"):                     # tf2_msgs/TFMessage: each transform has its header
                header = msg.transforms[0].header
            st = header.stamp if header is not None else msg.clock
            stamps[name].append(st.sec * 1_000_000_000 + st.nanosec)
            seen[name] = {"type": type(msg).__name__, "frame_id": header.frame_id if header is not None else None}
            if key == "state":
                seen[name].update(step=msg.step, altitude_m=msg.altitude_m, mass_kg=msg.mass_kg)
                poses["cg"][stamps[name][-1]] = msg.cg_from_nose_m
            elif key == "imu":
                seen[name].update(accel_z=msg.linear_acceleration.z, orientation_cov0=msg.orientation_covariance[0])
            elif key == "ground_truth":
                seen[name].update(child_frame_id=msg.child_frame_id, qw=msg.pose.pose.orientation.w)
                p, q = msg.pose.pose.position, msg.pose.pose.orientation
                poses["truth"][stamps[name][-1]] = [p.x, p.y, p.z, q.x, q.y, q.z, q.w]
            elif key == "tf":
                poses["tf"][stamps[name][-1]] = [tf_row(t) for t in msg.transforms]
            elif key == "tf_static":
                poses["static"] += [tf_row(t) for t in msg.transforms]
            elif key == "recorder_ack" and msg.participant == "recorder:closed":
                closed.append(stamps[name].pop())         # stamped 0: kept apart from the steps' acks
            elif key == "status" and msg.status != 0:
                done["at"] = time.monotonic()
        return cb

    for key, t in TOPICS.items():
        node.create_subscription(msg_class(t.type), t.name, make_cb(key, t.name), topic_profile(key))
    print("listening", flush=True)
    t0 = time.monotonic()
    while rclpy.ok() and time.monotonic() - t0 < 300:
        rclpy.spin_once(node, timeout_sec=0.1)
        if done["at"] is not None and time.monotonic() - done["at"] > 2.0:   # let the last messages in
            break
    with open(out_path, "w") as f:
        json.dump({"stamps": stamps, "seen": seen, "poses": poses, "closed": closed}, f)
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == "__main__":
    main()
