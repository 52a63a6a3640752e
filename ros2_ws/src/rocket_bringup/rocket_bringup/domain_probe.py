"""Which nodes are on a ROS domain, found before a run's own nodes start.

The launcher joins the run's domain for ``PROBE_S`` with a short-lived participant of its own (the nodes'
discovery settings), while its preflight builds the models, and refuses the run when nodes with the run's
node names are already there: a second run on a busy domain would otherwise answer the first run's lockstep
messages (cross-talk, and one of the two dies). A user's own nodes on the domain (a stack waiting for the
feed) do not make it busy.
"""
from __future__ import annotations

import os
import threading
import time

PROBE_S = 1.0                 # discovery of a running graph on this machine took under 0.5 s (6 of 6 nodes)


def node_names(domain_id: int, wait_s: float = PROBE_S, discovery_range: str = "LOCALHOST") -> list:
    """Names of the nodes discovered on `domain_id` within `wait_s` (this probe's own left out)."""
    import rclpy
    ctx = rclpy.context.Context()
    had = os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE")
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", discovery_range)   # read by rcl at init
    try:
        rclpy.init(context=ctx, domain_id=domain_id)
    finally:
        if had is None:
            os.environ.pop("ROS_AUTOMATIC_DISCOVERY_RANGE", None)
    try:
        node = rclpy.create_node("rocket_twin_domain_probe", context=ctx, start_parameter_services=False,
                                 enable_rosout=False)
        time.sleep(wait_s)                     # discovery runs in the middleware's own threads
        return sorted({name for name, _ in node.get_node_names_and_namespaces()} - {node.get_name()})
    finally:
        rclpy.try_shutdown(context=ctx)


class Probe:
    """node_names on a thread: start it, do other work, then ``result()``."""

    def __init__(self, domain_id: int, wait_s: float = PROBE_S):
        self._out = {}

        def run():
            try:
                self._out["names"] = node_names(domain_id, wait_s)
            except Exception as exc:  # noqa: BLE001 - a probe that fails does not stop the run
                self._out["error"] = exc
        self._t = threading.Thread(target=run, name="domain-probe", daemon=True)
        self._t.start()

    def result(self, timeout: float = 30.0) -> list:
        self._t.join(timeout)
        return self._out.get("names", [])
