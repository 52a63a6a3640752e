"""Replay a recorded run: republish the topics of an MCAP file in log-time order.

``rocket-twin replay FILE.mcap`` publishes the recorded CDR bytes unchanged (``/clock`` included,
so subscribers with ``use_sim_time`` follow the recorded sim clock), with the recorded QoS
(reliable, transient local for latched topics). Options (``ReplayOptions``):

- ``--rate R``: R times the recorded sim time; 0 = as fast as every matched reliable subscriber
  acknowledges: at most ``WINDOW`` messages per topic go out before the publisher waits for all of
  them to be acknowledged (``Publisher.wait_for_all_acked``), so a publisher's history (depth 1000)
  never overwrites a message a subscriber has not got;
- ``--start S`` / ``--end S``: the sim-time window [s] (log time); ``--loop N``: play it N times;
- ``--topics T ...`` / ``--exclude T ...``: topics to keep / leave out; the lockstep's own
  ``/lockstep/*`` topics are left out unless ``--lockstep`` (they are the graph's protocol, not data);
- ``--remap FROM:=TO``: publish a topic under another name;
- ``--wait-for N``: start once N subscriber nodes are matched on the replayed topics (default 1, at
  most ``wait_s``; 0: at once);
- keys, when stdin is a terminal (``Controls``; ``--no-keys`` turns them off): space pauses and resumes,
  ``s`` (while paused) publishes the next instant of the recording (the messages of its next log time)
  and pauses again, ``q`` stops. A pause holds the clock: after it, the rate goes on from where it was.

A topic whose message type is not installed here (a recording of another rosbag2) is skipped
with a line saying so. A recording cut short (no summary, a killed writer) is read up to its last
complete record, and the reply says so (``ReplayResult.note``).
"""
from __future__ import annotations

import os
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from rocket_core.ros.participant import msg_class

WINDOW = 500                # messages per topic in flight at rate 0 (under the publishers' depth, DEPTH)
DEPTH = 1000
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
    keys: bool = False              # pause / step / quit from the terminal (Controls)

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
    stopped_at_s: float | None = None                # 'q' pressed: the log time it stopped before


class Stop(Exception):
    """'q' pressed."""


class Controls:
    """Pause, step and stop from the terminal (one key each, no Enter: the terminal in cbreak mode while the
    replay runs) or from any stream of those characters: space or p = pause / resume, s = one instant
    (while paused), q = stop. ``gate(log_ns)`` is called before each message: it returns at once while
    playing, and otherwise holds until the user lets the message go, returning the seconds it held."""

    def __init__(self, stream=None, say=None, alive=None):
        self.stream = stream if stream is not None else sys.stdin
        self.alive = alive or (lambda: True)     # False once the process is shutting down (SIGTERM, SIGINT)
        self.say = say or (lambda text: print(text, file=sys.stderr, flush=True))
        self.cond = threading.Condition()
        self.paused = False
        self.steps = 0
        self.quit = False
        self.last_ns = None          # the log time of the last instant let through
        self._restore = None

    def start(self):
        fd = self.stream.fileno()
        if os.isatty(fd):
            import termios
            import tty
            self._restore = (fd, termios.tcgetattr(fd))
            tty.setcbreak(fd)
        threading.Thread(target=self._read, args=(fd,), daemon=True).start()
        self.say("replay: keys: space = pause / resume, s = step (while paused), q = stop")
        return self

    def close(self):
        if self._restore is not None:
            import termios
            termios.tcsetattr(self._restore[0], termios.TCSADRAIN, self._restore[1])
            self._restore = None

    def _read(self, fd):
        while True:
            try:
                ch = os.read(fd, 1)
            except OSError:
                return
            if not ch:
                return               # end of the stream: the replay plays on
            self.key(ch.decode(errors="replace"))

    def key(self, ch: str):
        with self.cond:
            if ch in " p":
                self.paused = not self.paused
            elif ch == "s" and self.paused:
                self.steps += 1
            elif ch == "q":
                self.quit = True
            else:
                return
            self.cond.notify_all()

    def gate(self, log_ns: int) -> float:
        with self.cond:
            if self.quit or not self.alive():
                raise Stop
            if log_ns == self.last_ns:
                return 0.0           # the rest of an instant already begun: a pause or a step ends on its boundary
            held = 0.0
            if self.paused:
                t0 = time.monotonic()
                self.say(f"replay: paused at t = {log_ns * 1e-9:.3f} s")
                while not self.quit and self.paused and not self.steps and self.alive():
                    self.cond.wait(0.1)
                if self.quit or not self.alive():
                    raise Stop
                if self.paused:      # a step: this instant, then paused again
                    self.steps -= 1
                else:
                    self.say(f"replay: playing from t = {log_ns * 1e-9:.3f} s")
                held = time.monotonic() - t0
            self.last_ns = log_ns
            return held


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
    return QoSProfile(depth=DEPTH, reliability=ReliabilityPolicy.BEST_EFFORT if best_effort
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
        ctl = Controls(alive=rclpy.ok).start() if o.keys else None     # a paused replay still ends on SIGTERM
        try:
            _play(o, kept, pubs, channels, res, ctl, in_flight)
        except Stop:
            log(f"replay: stopped ({'q' if rclpy.ok() else 'signal'}) at t = {res.stopped_at_s:.3f} s")
        finally:
            if ctl is not None:
                ctl.close()
        if rclpy.ok():              # (after a signal the context is gone: nothing more goes out)
            for p in pubs.values():
                p.wait_for_all_acked(Duration(seconds=5.0))
            time.sleep(0.2)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return res


def _play(o, kept, pubs, channels, res, ctl, in_flight):
    from rclpy.duration import Duration
    for _ in range(o.loop):
        t_wall0, t_log0 = time.monotonic(), kept[0][0] if kept else 0
        for log_ns, cid, data in kept:
            if ctl is not None:
                res.stopped_at_s = log_ns * 1e-9
                t_wall0 += ctl.gate(log_ns)      # a pause holds the clock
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
