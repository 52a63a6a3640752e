"""The orphan backstop: a node whose launcher is gone ends within a bounded time, whatever it is doing.

A node started by the launcher stops cleanly when it sees the launcher gone (rocket_core.ros.participant's
watch: it logs, stops spinning, lets the recorder close its MCAP file, destroys its DDS entities). That stop
runs on the node's own executor and then in the middleware's destructors, and a DDS participant's
destruction is known to hang now and then (Fast DDS and Cyclone DDS issue threads on destructors waiting
on a futex): once in CI a node was still alive 10 s after its launcher had been killed.

``start_orphan_guard(launcher_pid)`` starts a daemon thread that looks at the parent pid every
``poll_s``. When the process has been re-parented (the launcher is gone, SIGKILL included) it arms
``alarm(limit_s)``: SIGALRM, left at its default action, makes the kernel end the process ``limit_s``
later unless it has exited by then, even if the main thread is stuck in C code holding the GIL. The
clean stop normally takes well under a second, so the alarm only ever ends a stop that hung. With the
launcher alive nothing is armed: the launcher's own stop (SIGINT, then SIGKILL after its grace) applies.
"""
from __future__ import annotations

import os
import signal
import threading
import time

ORPHAN_LIMIT_S = 5           # seconds from noticing the launcher gone to the kernel's SIGALRM
ORPHAN_POLL_S = 0.25


def start_orphan_guard(launcher_pid: int, limit_s: int = ORPHAN_LIMIT_S, poll_s: float = ORPHAN_POLL_S,
                       on_orphaned=None) -> threading.Thread | None:
    """Arm ``alarm(limit_s)`` once this process's parent is no longer ``launcher_pid``.

    Call from the main thread (it sets SIGALRM to its default action). ``on_orphaned``, if given, is
    called on the guard's thread just after the alarm is armed (a log line). Returns the thread, or
    None when ``launcher_pid`` is 0 (not started by a launcher) or is not this process's parent."""
    if limit_s < 1 or int(limit_s) != limit_s:
        raise ValueError(f"limit_s is {limit_s!r}; accepted: a whole number of seconds, at least 1 (alarm())")
    if not launcher_pid or os.getppid() != launcher_pid:
        return None
    signal.signal(signal.SIGALRM, signal.SIG_DFL)

    def _guard():
        while True:
            time.sleep(poll_s)
            if os.getppid() != launcher_pid:
                signal.alarm(int(limit_s))
                if on_orphaned is not None:
                    on_orphaned()
                return

    t = threading.Thread(target=_guard, name="orphan-guard", daemon=True)
    t.start()
    return t
