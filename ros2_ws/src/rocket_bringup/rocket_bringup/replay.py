"""Replay a recorded run: republish the topics of an MCAP file in log-time order.

``rocket-twin replay FILE.mcap`` publishes the recorded CDR bytes unchanged (``/clock`` included,
so subscribers with ``use_sim_time`` follow the recorded sim clock), with the recorded QoS
(reliable, transient local for latched topics). Options (``ReplayOptions``):

- ``--rate R``: R times the recorded sim time; 0 = as fast as every matched reliable subscriber
  acknowledges: at most ``WINDOW`` messages per topic go out before the publisher waits for all of
  them to be acknowledged (``Publisher.wait_for_all_acked``), so a publisher's history (depth 100)
  never overwrites a message a subscriber has not got;
- ``--start S`` / ``--end S``: the sim-time window [s] (log time); ``--loop N``: play it N times;
- ``--topics T ...`` / ``--exclude T ...``: topics to keep / leave out; the lockstep's own
  ``/lockstep/*`` topics are left out unless ``--lockstep`` (they are the graph's protocol, not data);
- ``--remap FROM:=TO``: publish a topic under another name;
- ``--wait-for N``: start once N subscriber nodes are matched on the replayed topics (default 1, at
  most ``wait_s``; 0: at once).

A topic whose message type is not installed here (a recording of another rosbag2) is skipped
with a line saying so. A recording cut short (no summary, a killed writer) is read up to its last
complete record, and the reply says so (``ReplayResult.note``).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

from rocket_core.ros.participant import msg_class

WINDOW = 50                 # messages per topic in flight at rate 0 (under the publishers' depth of 100)
LOCKSTEP_PREFIX = "/lockstep/"


class ReplayError(ValueError):
    """A recording replay cannot use (named, with what it accepts)."""


@dataclass
class ReplayOptions:
    rate: float = 1.0
    start_s: float | None = None
    end_s: float | None = None
    loop: int = 1
    topics: tuple = ()
    exclude: tuple = ()
    lockstep: bool = False
    remap: dict = field(default_factory=dict)
    wait_for: int = 1
    wait_s: float = 10.0

    def keeps(self, topic: str) -> bool:
        if self.topics:
            return topic in self.topics
        if topic in self.exclude:
            return False
        return self.lockstep or not topic.startswith(LOCKSTEP_PREFIX)

    def in_window(self, log_ns: int) -> bool:
        t = log_ns * 1e-9
        return (self.start_s is None or t >= self.start_s - 1e-9) and (self.end_s is None or t <= self.end_s + 1e-9)


@dataclass
class ReplayResult:
    published: int = 0
    per_topic: dict = field(default_factory=dict)
    skipped: list = field(default_factory=list)      # (topic, reason)
    note: str = ""


def check_recording(path: Path):
    """Refuse a file that is not an MCAP recording of the ros2 profile, saying what it is."""
    from mcap.exceptions import McapError
    from mcap.reader import make_reader
    with open(path, "rb") as f:
        head = f.read(8)
        if head[:5] != b"\x89MCAP":
            raise ReplayError(f"{path}: not an MCAP file (it starts with {head!r}); accepted: an MCAP recording, "
                              f"such as runs/<name>/<name>.mcap")
        f.seek(0)
        try:
            header = make_reader(f).get_header()
        except McapError as exc:
            raise ReplayError(f"{path}: unreadable MCAP header ({exc})") from None
    if header.profile != "ros2":
        raise ReplayError(f"{path}: MCAP profile {header.profile!r} (written by {header.library!r}); accepted: "
                          f"the 'ros2' profile of rosbag2 and this twin's recorder (CDR messages)")


def read_recording(path: Path):
    """(channels: id -> (topic, type, metadata), messages: [(log_time, channel id, data)] in log-time order,
    note) of the kept topics in the window; a file cut short is read up to its last complete record."""
    from .mcap_io import complete_records
    check_recording(path)
    schemas, channels, records, cut = complete_records(path)
    messages = [(m.log_time, m.channel_id, m.data) for m in records]
    note = "" if cut is None else (f"the file is cut short ({type(cut).__name__}); replayed what it holds up to its "
                                   f"last complete record: {len(messages)} messages")
    out_channels = {}
    for cid, ch in channels.items():
        if ch.message_encoding != "cdr":
            raise ReplayError(f"{path}: topic {ch.topic} is encoded {ch.message_encoding!r}; accepted: cdr")
        schema = schemas.get(ch.schema_id)
        out_channels[cid] = (ch.topic, schema.name if schema else "", ch.metadata)
    messages.sort(key=lambda m: m[0])
    return out_channels, messages, note


def _qos(meta: dict):
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    text = meta.get("offered_qos_profiles", "")
    durable = "transient_local" in text
    best_effort = "best_effort" in text and "reliable" not in text
    return QoSProfile(depth=100, reliability=ReliabilityPolicy.BEST_EFFORT if best_effort
                      else ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL if durable else DurabilityPolicy.VOLATILE)


def _matched_nodes(node, pubs) -> set:
    """Subscriber nodes on the replayed topics whose every subscription is matched by its publisher."""
    names, unmatched = set(), set()
    for p in pubs.values():
        found = node.get_subscriptions_info_by_topic(p.topic_name)
        here = {(i.node_namespace, i.node_name) for i in found}
        names |= here
        if p.get_subscription_count() < len(found):
            unmatched |= here
    return names - unmatched - {(node.get_namespace(), node.get_name())}


def replay(path: Path, options: ReplayOptions | None = None, log=print) -> ReplayResult:
    """Republish `path` with `options`; returns what was published."""
    import rclpy
    from rclpy.duration import Duration
    from rclpy.node import Node
    o = options or ReplayOptions()
    channels, messages, note = read_recording(Path(path))
    res = ReplayResult(note=note)
    rclpy.init()
    node = Node("replay")
    try:
        pubs = {}
        for cid, (topic, type_name, meta) in channels.items():
            if not o.keeps(topic):
                continue
            try:
                cls = msg_class(type_name)
            except (ImportError, AttributeError, ValueError):
                res.skipped.append((topic, f"type {type_name!r} is not installed here"))
                log(f"replay: skipping {topic}: its type {type_name!r} is not installed here")
                continue
            pubs[cid] = node.create_publisher(cls, o.remap.get(topic, topic), _qos(meta))
        t_end = time.monotonic() + o.wait_s
        while o.wait_for > 0 and time.monotonic() < t_end and len(_matched_nodes(node, pubs)) < o.wait_for:
            time.sleep(0.05)
        kept = [m for m in messages if m[1] in pubs and o.in_window(m[0])]
        in_flight = {}
        for _ in range(o.loop):
            t_wall0, t_log0 = time.monotonic(), kept[0][0] if kept else 0
            for log_ns, cid, data in kept:
                if o.rate > 0:
                    delay = t_wall0 + (log_ns - t_log0) * 1e-9 / o.rate - time.monotonic()
                    if delay > 0:
                        time.sleep(delay)
                elif in_flight.get(cid, 0) >= WINDOW:
                    pubs[cid].wait_for_all_acked(Duration(seconds=10.0))
                    in_flight[cid] = 0
                pubs[cid].publish(data)
                in_flight[cid] = in_flight.get(cid, 0) + 1
                topic = channels[cid][0]
                res.per_topic[topic] = res.per_topic.get(topic, 0) + 1
                res.published += 1
        for p in pubs.values():
            p.wait_for_all_acked(Duration(seconds=5.0))
        time.sleep(0.2)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return res
