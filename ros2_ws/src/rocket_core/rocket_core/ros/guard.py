"""Checks where lockstep data enters a node: in sequence, stamped at its step, finite, of physical size.

Who may send: every node of a run puts its readers in the run's own DDS partition and its writers in
that partition and the default one (rocket_bringup.isolation), so a writer of any other participant on
the domain never reaches the run's nodes, while every ordinary subscriber still hears the run. What is
left to check is what the run's own producers send: each per-step input carries one message per step,
steps 0, 1, 2, ... in order (reliable, one producer per topic), stamped k * dt, with every floating-point
field finite and at most ``LIMIT`` in size (their magnitudes' sum, checked in one pass, at most ``LIMIT``).
A message that breaks this is not used: the node stops the run with a line naming the topic, the step,
the field and the publishers on the topic (``refused input:``, which the launcher shows as the headline). rclpy hands a subscription callback no writer id (Jazzy's
message info has timestamps and sequence numbers only, and its EventsExecutor passes none), so the
publishers are named from the ROS graph.
"""
from __future__ import annotations

import time
from itertools import compress

from rocket_core.schedule import TOPICS

from . import conversions as cv
from .cdr import BASIC_LEAF

GRAPH_SETTLE_S = 1.0
UNKNOWN_NODE = "_NODE_NAME_UNKNOWN_"      # what the ROS graph names an endpoint whose node it has not yet heard of
LIMIT = 1e12          # SI units: far above any value of a sounding-rocket flight (ECEF 6.4e6 m, 1e5 Pa, 1e6 N)
REFUSED = "refused input: "


def _float_mask(codec) -> tuple:
    """True at the flat values that are floating-point numbers (float64 / float32 leaves)."""
    mask = []
    for _path, kind, fmt, n in codec.leaves:
        mask += [kind == BASIC_LEAF and fmt in "df"] * (n if kind == BASIC_LEAF else 1)
    return tuple(mask)


class InputCheck:
    """The sequence and value check of one per-step input topic (a key of conversions.READERS)."""

    def __init__(self, key: str, dt: float | None):
        """dt: the exchange step [s]; None: the stamps are not checked (a recording read without its config)."""
        self.key = key
        self.topic = TOPICS[key].name
        self.codec = cv.READERS[key][0]
        self.dt = dt
        self.mask = _float_mask(self.codec)
        self.next_step = 0

    def take(self, data) -> tuple:
        """(step, flat values, problem) of one serialised message; problem None when it is the step due."""
        try:
            v = self.codec.decode(data)
        except Exception as exc:  # noqa: BLE001 - not this topic's layout
            return None, None, f"unreadable as {TOPICS[self.key].type} ({exc})"
        return v[cv.STEP], v, self.problem(v)

    def problem(self, v: tuple):
        """What is wrong with the flat values of one message (None when nothing is): also advances the sequence."""
        step = v[cv.STEP]
        if step != self.next_step:
            return f"step {step} arrived where step {self.next_step} was due (out of sequence)"
        if self.dt is not None and (v[0], v[1]) != cv.stamp_pair(step * self.dt):
            return f"stamp {v[0]} s {v[1]} ns is not the time of step {step} ({step * self.dt:.6f} s)"
        # one pass: the sum of the magnitudes is NaN for a NaN anywhere, inf for an infinity, and above LIMIT
        # for any field above it (physical values sum to far less: about 1e8 for a state)
        if not sum(map(abs, compress(v, self.mask))) <= LIMIT:
            flagged = [i for i, (x, f) in enumerate(zip(v, self.mask)) if f and not abs(x) <= LIMIT]
            if flagged:
                bad = flagged[0]
                return f"field '{self.codec.names[bad]}' = {v[bad]!r} (accepted: finite, at most {LIMIT:g} in size)"
            bad = max((i for i, f in enumerate(self.mask) if f), key=lambda i: abs(v[i]))
            return (f"float fields whose magnitudes sum to more than {LIMIT:g} (the largest: "
                    f"'{self.codec.names[bad]}' = {v[bad]!r})")
        self.next_step = step + 1
        return None


def publishers_text(node, key: str, settle_s: float = GRAPH_SETTLE_S) -> str:
    """The publishers the ROS graph shows on a topic, each marked as the schedule's producer or not.

    A message can arrive before the graph lists its writer (the DDS match delivers data; rmw's graph cache
    learns of the writer and its node's name on its own thread): while the graph shows no publisher outside
    the schedule's producers, or one not yet named, it is asked again for up to ``settle_s`` (an error path:
    the run is stopping; a refused message of the producer itself waits that long)."""
    topic = TOPICS[key]
    deadline = time.monotonic() + settle_s
    while True:
        try:
            infos = node.get_publishers_info_by_topic(topic.name)
        except Exception:  # noqa: BLE001 - a graph query during shutdown: say what the schedule expects
            infos = []
            break
        names = [i.node_name for i in infos]
        if (UNKNOWN_NODE not in names and any(n not in topic.producers for n in names)) \
                or time.monotonic() >= deadline:
            break
        time.sleep(0.05)
    if not infos:
        return f"publishers on the topic: none left in the graph (the schedule's producer: {', '.join(topic.producers)})"
    named = [f"a participant not yet named in the graph (gid {bytes(i.endpoint_gid).hex()})"
             if i.node_name == UNKNOWN_NODE else
             f"'{i.node_namespace.rstrip('/')}/{i.node_name}'"
             + (" (the schedule's producer)" if i.node_name in topic.producers else " (not in the schedule)")
             for i in infos]
    return "publishers on the topic: " + ", ".join(named)


def refusal(node, key: str, step, problem: str) -> str:
    """The line a node logs (and dynamics puts in the run's status) when it refuses an input."""
    return f"{REFUSED}{TOPICS[key].name} at step {step}: {problem}; {publishers_text(node, key)}"
