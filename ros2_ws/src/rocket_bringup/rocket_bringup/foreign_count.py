"""How many messages foreign writers sent on a run's lockstep topics (none of them reached the run).

The run's nodes read in the run's own DDS partition (rocket_bringup.isolation), so a foreign writer's
messages are never delivered to them and they cannot count them. Once the recorder has named a foreign
publisher, the launcher joins the domain itself, in the default partition, with a best-effort reader on each
lockstep topic (reliable, with the topic's QoS: a best-effort one heard some messages twice): it hears the
run's own messages (its writers are in the default partition too) and the foreign ones. After the run, every message it heard that the recording does not hold, byte for byte, was a
foreign one. The count starts when the first foreign publisher is seen (the recorder looks once a second,
the launcher reads its log once a second): the figure is a lower bound, and the summary says so.
"""
from __future__ import annotations

import threading
import time
from collections import Counter

from rocket_core.schedule import TOPICS

LOCKSTEP_KEYS = tuple(k for k, t in TOPICS.items() if t.qos == "lockstep")     # the lockstep protocol's topics


def _key(data) -> int:
    """A message's identity: its bytes without the trailing zeros (the CDR padding to 4 bytes differs between
    a writer's own process, where the recorder heard its acknowledgements, and another)."""
    return hash(bytes(data).rstrip(b"\0"))


class ForeignCounter:
    """A reader of the lockstep topics on a thread of the launcher, from its creation to ``stop``."""

    def __init__(self, domain_id: int, t_run_s: float = 0.0):
        self.domain_id = domain_id
        self.since_s = t_run_s            # wall-clock seconds into the run when counting began
        self.heard = {}                   # topic -> Counter of the hashes of the bytes heard (this process's hash)
        self._stop = threading.Event()
        self._ready = threading.Event()
        self.error = None
        self._thread = threading.Thread(target=self._run, name="foreign-count", daemon=True)
        self._thread.start()
        self._ready.wait(10.0)

    def _run(self):
        try:
            import rclpy
            from rclpy.executors import SingleThreadedExecutor
            from rocket_core.ros.participant import msg_class
            from rocket_core.ros.qos import topic_profile
            from .domain_probe import join_domain
            ctx = join_domain(self.domain_id)
            try:
                node = rclpy.create_node("rocket_twin_foreign_count", context=ctx, start_parameter_services=False,
                                         enable_rosout=False)
                for key in LOCKSTEP_KEYS:
                    topic = TOPICS[key]
                    heard = self.heard.setdefault(topic.name, Counter())
                    node.create_subscription(msg_class(topic.type), topic.name,
                                             lambda data, h=heard: h.update((_key(data),)), topic_profile(key),
                                             raw=True)
                ex = SingleThreadedExecutor(context=ctx)
                ex.add_node(node)
                self._ready.set()
                while not self._stop.is_set():
                    ex.spin_once(timeout_sec=0.05)
            finally:
                rclpy.try_shutdown(context=ctx)
        except Exception as exc:  # noqa: BLE001 - counting is an extra: a failure is said, the run goes on
            self.error = exc
            self._ready.set()

    def stop(self, linger_s: float = 0.2):
        time.sleep(linger_s)
        self._stop.set()
        self._thread.join(10.0)


def foreign_messages(heard: dict, mcap_path) -> dict:
    """topic -> messages heard that the recording does not hold (the foreign writers' ones)."""
    from mcap.reader import make_reader
    from rocket_core.ros import conversions as cv
    recorded = {t: Counter() for t in heard}
    last_step = 0
    with open(mcap_path, "rb") as f:
        for _, channel, message in make_reader(f).iter_messages(topics=list(heard)):
            recorded[channel.topic].update((_key(message.data),))
            if channel.topic == "/rocket/state":
                last_step = max(last_step, cv.STATE.decode(message.data)[cv.STEP])
    # the recorder's last word, sent once the file is closed: the run's own, not in the recording
    closed = "/lockstep/recorder_ack"
    if closed in recorded:
        recorded[closed].update(_key(cv.ack_to_cdr(s, 0.0, "recorder:closed")) for s in {last_step, 0})
    return {t: sum(max(0, n - recorded[t][h]) for h, n in c.items()) for t, c in heard.items()}
