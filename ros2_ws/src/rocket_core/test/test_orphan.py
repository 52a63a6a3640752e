"""The orphan backstop (rocket_core.orphan) in a real process tree: a child whose stop hangs (it sleeps, as a
DDS destructor stuck on a futex would) is ended by the kernel's SIGALRM once its parent is killed with
SIGKILL, and not before; without the guard the same child outlives its parent.

The tree: this test -> reaper (a child subreaper, so the orphan is re-parented to it and its end can be
waited for and its signal read) -> parent -> child."""
import json
import signal
import subprocess
import sys
import textwrap

import pytest

from rocket_core.orphan import start_orphan_guard

CHILD = textwrap.dedent("""
    import os, sys, time
    from rocket_core.orphan import start_orphan_guard
    guarded = start_orphan_guard(os.getppid() if sys.argv[1] == "guard" else 0, limit_s=1, poll_s=0.05)
    print("guarded" if guarded else "unguarded", flush=True)
    time.sleep(3600)                                   # a stop that hangs
""")

REAPER = textwrap.dedent("""
    import ctypes, json, os, signal, subprocess, sys, time
    PR_SET_CHILD_SUBREAPER = 36
    assert ctypes.CDLL(None, use_errno=True).prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0) == 0
    child_src, modes = sys.argv[1], sys.argv[2:]
    parents, out = {}, {}
    for mode in modes:                                 # both trees at once: one wait for the two
        parents[mode] = subprocess.Popen([sys.executable, "-c",
            "import subprocess, sys; c = subprocess.Popen([sys.executable, '-c', sys.argv[1], sys.argv[2]],"
            " stdout=subprocess.PIPE, text=True); print(c.pid, c.stdout.readline().strip(), flush=True);"
            " __import__('time').sleep(3600)", child_src, mode], stdout=subprocess.PIPE, text=True)
    for mode, parent in parents.items():
        pid, said = parent.stdout.readline().split()
        out[mode] = {"pid": int(pid), "said": said, "signal": None, "after_s": None}
    time.sleep(1.5)                                    # past the guard's limit: it must not fire yet
    for mode, parent in parents.items():
        out[mode]["alive_before"] = os.path.exists(f"/proc/{out[mode]['pid']}")
        parent.kill(); parent.wait()
    t0 = time.monotonic()
    waiting = {r["pid"]: r for r in out.values()}
    while waiting and time.monotonic() - t0 < 2.5:     # the orphans are now this process's children
        for pid, r in list(waiting.items()):
            done, status = os.waitpid(pid, os.WNOHANG)
            if done:
                r["signal"] = os.WTERMSIG(status) if os.WIFSIGNALED(status) else None
                r["after_s"] = time.monotonic() - t0
                del waiting[pid]
        time.sleep(0.02)
    for pid in waiting:
        os.kill(pid, signal.SIGKILL); os.waitpid(pid, 0)
    print(json.dumps(out))
""")


@pytest.fixture(scope="module")
def trees() -> dict:
    """mode -> what became of its child: said (guarded or not), alive_before (its parent's kill), signal and
    after_s (its end, seconds after the kill; None where it outlived the wait and was killed here)."""
    p = subprocess.run([sys.executable, "-c", REAPER, CHILD, "guard", "none"], capture_output=True, text=True,
                       timeout=60)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout.strip().splitlines()[-1])


def test_a_hung_orphan_is_ended_by_sigalrm_within_the_limit(trees):
    r = trees["guard"]
    assert r["said"] == "guarded" and r["alive_before"]          # the guard does nothing while the parent lives
    assert r["signal"] == signal.SIGALRM
    assert 0.9 < r["after_s"] < 1.0 + 0.05 + 1.0                   # limit_s, one poll, and a loaded machine's slack


def test_without_the_guard_the_hung_child_outlives_its_parent(trees):
    r = trees["none"]
    assert r["said"] == "unguarded" and r["alive_before"] and r["signal"] is None


def test_the_guard_refuses_what_alarm_cannot_arm_and_stays_off_outside_a_launcher():
    with pytest.raises(ValueError, match=r"limit_s is 0.5; accepted: a whole number of seconds, at least 1"):
        start_orphan_guard(1, limit_s=0.5)
    assert start_orphan_guard(0) is None
