"""Which nodes are on a ROS domain, found before a run's own nodes start.

A second run on a busy domain would answer the first run's lockstep messages (cross-talk, and one of the
two dies), so the launcher refuses a domain on which nodes with the run's node names already are. First,
without joining anything, it looks whether any process on this host has bound a UDP port of the domain's
range (RTPS: 7400 + 250 d to 7400 + 250 d + 249; every DDS participant on the domain binds one): if none,
the domain is free at once. Otherwise (another run, or a user's stack waiting for the feed) it joins the
domain with a short-lived participant of its own, with the nodes' discovery settings, on a thread while
the preflight builds the models, and looks for the run's node names for up to ``PROBE_S``, stopping as soon
as one is seen. A user's own nodes do not make the domain busy.
"""
from __future__ import annotations

import os
import threading
import time

PROBE_S = 3.0          # the longest wait for another run's names: discovery under full load took over 1 s
RTPS_PB, RTPS_DG = 7400, 250


def domain_in_use(domain_id: int) -> bool:
    """True when a process on this host has bound a UDP port of the domain's RTPS range."""
    lo = RTPS_PB + RTPS_DG * domain_id
    for table in ("/proc/net/udp", "/proc/net/udp6"):
        try:
            with open(table) as f:
                rows = f.readlines()[1:]
        except OSError:
            return True                        # cannot tell: look by name
        for row in rows:
            port = int(row.split()[1].rsplit(":", 1)[1], 16)
            if lo <= port < lo + RTPS_DG:
                return True
    return False


def join_domain(domain_id: int, discovery_range: str = "LOCALHOST"):
    """An rclpy context of the launcher's own on `domain_id`, with the nodes' discovery settings and no signal
    handlers (the launcher's own handle SIGINT / SIGTERM); the caller shuts it down."""
    import rclpy
    from rclpy.signals import SignalHandlerOptions
    ctx = rclpy.context.Context()
    had = os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE")
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", discovery_range)   # read by rcl at init
    try:
        rclpy.init(context=ctx, domain_id=domain_id, signal_handler_options=SignalHandlerOptions.NO)
    finally:
        if had is None:
            os.environ.pop("ROS_AUTOMATIC_DISCOVERY_RANGE", None)
    return ctx


def node_names(domain_id: int, wait_s: float = PROBE_S, stop_at=(), discovery_range: str = "LOCALHOST") -> list:
    """Names of the nodes discovered on `domain_id` within `wait_s` (this probe's own left out); returns early
    once any of `stop_at` is seen."""
    import rclpy
    ctx = join_domain(domain_id, discovery_range)
    try:
        node = rclpy.create_node("rocket_twin_domain_probe", context=ctx, start_parameter_services=False,
                                 enable_rosout=False)
        t_end = time.monotonic() + wait_s
        while True:                            # discovery runs in the middleware's own threads
            names = {name for name, _ in node.get_node_names_and_namespaces()} - {node.get_name()}
            if names & set(stop_at) or time.monotonic() >= t_end:
                return sorted(names)
            time.sleep(0.1)
    finally:
        rclpy.try_shutdown(context=ctx)


class Probe:
    """The nodes named `names` found on the domain: start it, do other work, then ``result()``."""

    def __init__(self, domain_id: int, names, wait_s: float = PROBE_S):
        self._out = {"names": []}
        self.names = tuple(names)
        self._t = None
        if not domain_in_use(domain_id):
            return

        def run():
            try:
                self._out["names"] = node_names(domain_id, wait_s, stop_at=self.names)
            except Exception as exc:  # noqa: BLE001 - a probe that fails does not stop the run
                self._out["error"] = exc
        self._t = threading.Thread(target=run, name="domain-probe", daemon=True)
        self._t.start()

    def result(self, timeout: float = 30.0) -> list:
        """The run's node names found on the domain (empty: free)."""
        if self._t is not None:
            self._t.join(timeout)
        return sorted(set(self._out["names"]) & set(self.names))
