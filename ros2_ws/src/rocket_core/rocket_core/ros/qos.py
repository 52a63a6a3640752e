"""The QoS profiles of the schedule (rocket_core.schedule.QOS) as rclpy profiles."""
from __future__ import annotations

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from rocket_core.schedule import QOS, TOPICS

_REL = {"reliable": ReliabilityPolicy.RELIABLE, "best_effort": ReliabilityPolicy.BEST_EFFORT}
_DUR = {"volatile": DurabilityPolicy.VOLATILE, "transient_local": DurabilityPolicy.TRANSIENT_LOCAL}


def profile(name: str) -> QoSProfile:
    rel, dur, depth = QOS[name]
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth, reliability=_REL[rel], durability=_DUR[dur])


def topic_profile(key: str) -> QoSProfile:
    return profile(TOPICS[key].qos)


def offered_qos_yaml(topic) -> str:
    """A schedule topic's ``offered_qos_profiles`` in a recording: one item per producer (a TopicSpec)."""
    return "".join(qos_yaml(profile(topic.qos)) for _ in topic.producers)


def qos_yaml(p: QoSProfile) -> str:
    """One offered_qos_profiles item in rosbag2's version-9 YAML (string enums)."""
    rel = {ReliabilityPolicy.RELIABLE: "reliable", ReliabilityPolicy.BEST_EFFORT: "best_effort"}.get(
        p.reliability, "system_default")
    dur = {DurabilityPolicy.VOLATILE: "volatile", DurabilityPolicy.TRANSIENT_LOCAL: "transient_local"}.get(
        p.durability, "system_default")
    hist = {HistoryPolicy.KEEP_LAST: "keep_last", HistoryPolicy.KEEP_ALL: "keep_all"}.get(p.history, "system_default")
    inf = "    sec: 9223372036\n    nsec: 854775807\n"
    return (f"- history: {hist}\n  depth: {p.depth}\n  reliability: {rel}\n  durability: {dur}\n"
            f"  deadline:\n{inf}  lifespan:\n{inf}  liveliness: automatic\n"
            f"  liveliness_lease_duration:\n{inf}  avoid_ros_namespace_conventions: false\n")
