"""recorder node: writes every topic of the schedule to MCAP, raw CDR, log time = the sim time it was published.

The log time is the header stamp, plus the latency for a topic stamped at its time of validity
(``schedule.publish_delays_s``: the GNSS fix and velocity).

It is a lockstep participant: it acknowledges each state it has written, so dynamics
never runs more than one step ahead of it. On /lockstep/status FINISHED it drains
until every per-step topic holds the final step and nothing has arrived for ``QUIET_S``, closes the
file, and says ``recorder:closed``; on ABORTED or SIGINT it closes what it has.

The quiet time: DDS orders the messages of one writer, not those of two. The sensor node's last
navigation message and its acknowledgement of the final window are two writers; where the network
loses a packet (separate hosts, rocket_bringup.hosts) the acknowledgement can arrive while the other
waits for its repair (the next heartbeat: 5 ms there), and the file would close without it.
"""
from __future__ import annotations

import os
import sys
import time
from pathlib import Path

from rclpy.node import Node
from rcl_interfaces.msg import ParameterDescriptor
from rocket_msgs.msg import RunStatus, StepAck

from rocket_core.ros import conversions as cv
from rocket_core.ros.guard import UNKNOWN_NODE
from rocket_core.ros.participant import (EXIT_OK, load_node_config, msg_class, producers_of, spin_node, steady_timer,
                                         wait_matched)
from rocket_core.ros.qos import offered_qos_yaml, profile
from rocket_core.schedule import ACK_EVERY, TOPICS, acknowledges, inputs_of, outputs_of, publish_delays_s

from .mcap_io import BagWriter, stamp_ns

DRAIN_TIMEOUT_S = 5.0
QUIET_S = 0.2                  # drained: nothing more for this long (40 heartbeat periods between hosts)
WATCH_PUBLISHERS_S = 1.0
FOREIGN = "foreign publisher on "


class RecorderNode(Node):
    def __init__(self):
        super().__init__("recorder")
        self.exit_code = None
        self.cfg = load_node_config(self)
        self.declare_parameter("run_dir", "", ParameterDescriptor(description="folder of this run's MCAP file"))
        run_dir = self.get_parameter("run_dir").value or str(Path(self.cfg.recorder.output_dir) / self.cfg.mission.name)
        self.bag = BagWriter(Path(run_dir), self.cfg.mission.name, self.cfg.recorder.chunk_size_bytes)
        self.bag.custom_data["ros_domain_id"] = os.environ.get("ROS_DOMAIN_ID", "0")
        self.last_step = {}
        self.sensor_acked = -1         # the last sensor acknowledgement written (the drain waits for the final one)
        delays = publish_delays_s(self.cfg)
        subs = {}
        for key, topic in TOPICS.items():
            qos = profile(topic.qos)
            self.bag.add_topic(topic.name, topic.type, offered_qos_yaml(topic))
            delay_ns = round(delays.get(key, 0.0) * 1e9)
            subs[key] = self.create_subscription(msg_class(topic.type), topic.name,
                                                 self._make_cb(key, topic.name, delay_ns), qos, raw=True)
        # ready once it has also discovered the writers of what the schedule has it record (wait_matched)
        self.subs = {k: subs[k] for k in inputs_of("recorder")}
        self.sources, self.settling_in = producers_of(self.subs), {}
        (ack,) = outputs_of("recorder")
        self.ack_pub = self.create_publisher(StepAck, TOPICS[ack].name, profile(TOPICS[ack].qos))
        self.ready_pub = self.create_publisher(StepAck, TOPICS["ready"].name, profile("latched"))
        self.is_ready = False
        self.final_step = None
        self.final_since = None
        self.last_arrival = time.monotonic()
        self.exit_at = None
        self.endpoints = {}            # (topic, node name) -> the first writer seen (the run's own)
        self.foreign = set()           # writers on the run's topics that are not the run's (said once each)
        steady_timer(self, 0.05, self._tick)
        steady_timer(self, WATCH_PUBLISHERS_S, self._watch_publishers)

    def _make_cb(self, key, name, delay_ns=0):
        def cb(data):
            if self.bag.closed:
                return
            self.last_arrival = time.monotonic()
            try:
                log_ns = stamp_ns(data, TOPICS[key].type) + delay_ns if delay_ns else None
            except Exception:  # noqa: BLE001 - an unreadable message: BagWriter.write refuses it below
                log_ns = -1
            if not self.bag.write(name, data, log_ns):
                # never die on what a foreign sender put on a topic: say so once per topic, count it
                if self.bag.rejected[name] == 1:
                    self.get_logger().warning(f"recorder: a message on {name} with a negative or unreadable stamp "
                                              f"was not recorded (further ones are counted in silence)")
                return
            if key == "state":
                try:
                    step = cv.STATE.decode(data)[cv.STEP]
                except Exception:  # noqa: BLE001 - not a state of this graph's layout (recorded as it came)
                    return
                if acknowledges(step):
                    self.ack_pub.publish(cv.ack_to_cdr(step, stamp_ns(data) * 1e-9, "recorder"))
            elif key == "sensor_ack":
                self.sensor_acked = max(self.sensor_acked, cv.ack_from_cdr(data)[0])
            elif key == "status":
                self._on_status(data)
        return cb

    def _on_status(self, data):
        from rclpy.serialization import deserialize_message
        msg = deserialize_message(data, RunStatus)
        if msg.status in (RunStatus.FINISHED, RunStatus.ABORTED):
            self.final_step = msg.final_step if msg.status == RunStatus.FINISHED else None
            self.final_since = time.monotonic()

    def _watch_publishers(self):
        """Say (once each) which writers on the run's topics are not the run's: a node the schedule does not
        name as the topic's producer, or a second writer under a producer's name. None of them reaches the
        run's nodes or this recording (rocket_bringup.isolation); the launcher puts these lines in the summary."""
        if self.bag.closed:
            return
        for topic in TOPICS.values():
            for info in self.get_publishers_info_by_topic(topic.name):
                gid = bytes(info.endpoint_gid).hex()
                if gid in self.foreign or info.node_name == UNKNOWN_NODE:
                    continue        # said already, or discovered before its node's name: looked at again later
                name = f"{info.node_namespace.rstrip('/')}/{info.node_name}"
                if info.node_name in topic.producers and info.node_namespace == "/":
                    if self.endpoints.setdefault((topic.name, info.node_name), gid) == gid:
                        continue
                    why = f"a second writer named '{info.node_name}'"
                else:
                    why = "not a producer of this run"
                self.foreign.add(gid)
                self.get_logger().warning(f"{FOREIGN}{topic.name}: node '{name}' ({why}); its messages did not reach "
                                          f"the run's nodes and are not in the recording (the run's DDS partition)")

    def _drained(self):
        n = self.final_step + 1
        per_step = [t.name for t in TOPICS.values() if t.per_step]
        # the sensor's acknowledgement of the final step's window reaches dynamics before FINISHED, and
        # may reach the recorder after it
        final_ack = (self.final_step // ACK_EVERY) * ACK_EVERY
        return all(self.bag.counts[name] >= n for name in per_step) and self.sensor_acked >= final_ack

    def _tick(self):
        if self.exit_at is not None:
            # linger so that the reliable 'closed' message reaches dynamics before the writer goes
            if time.monotonic() >= self.exit_at:
                self.exit_code = EXIT_OK
            return
        if not self.is_ready:
            if (self.ready_pub.get_subscription_count() >= 1 and self.ack_pub.get_subscription_count() >= 1
                    and not wait_matched(self, self.subs, self.sources, self.settling_in)):
                self.ready_pub.publish(cv.ack_to_cdr(StepAck.READY, 0.0, "recorder"))
                self.is_ready = True
            return
        if self.final_since is None:
            return
        now = time.monotonic()
        waited = now - self.final_since
        drained = self.final_step is not None and self._drained() and now - self.last_arrival >= QUIET_S
        if drained or waited > (DRAIN_TIMEOUT_S if self.final_step is not None else 0.5):
            self.close()
            self.ack_pub.publish(cv.ack_to_cdr(self.final_step or 0, 0.0, "recorder:closed"))
            self.exit_at = time.monotonic() + 0.5

    def close(self):
        if not self.bag.closed:
            try:
                self._watch_publishers()       # a last look: a writer whose node name came in since
            except Exception:  # noqa: BLE001 - the graph is gone (shutdown): the file matters, not the look
                pass
            self.bag.close()
            self.get_logger().info(f"wrote {sum(self.bag.counts.values())} messages to {self.bag.path}"
                                   + (f"; not recorded (bad stamp): {self.bag.rejected}" if self.bag.rejected else ""))

    def on_shutdown(self):
        self.close()


def main():
    sys.exit(spin_node(RecorderNode))


if __name__ == "__main__":
    main()
