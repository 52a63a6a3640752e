"""Fast DDS shared-memory files of a run's own processes: noted while they live, removed once they are dead.

Fast DDS's shared-memory transport keeps, in /dev/shm, a segment per participant (``fastrtps_<id>``) and
one per listening port (``fastrtps_port<N>``), each with lock files (``<name>_el``, ``<name>_sl``) that
the owners hold with ``flock`` while they live, and a port's ``sem.<name>_mutex``. A process that exits
cleanly removes its own; one killed with SIGKILL leaves them behind. The launcher notes the segments its
node processes have mapped (``/proc/<pid>/maps``) while they run, and when the run ends removes those no
live process holds: a lock that can be taken exclusively has no owner left (the test Fast DDS's own
``fastdds shm clean`` makes); a port whose lock file is gone has no listener left. Files of other runs are
not touched: they are not mapped by this run's processes (its own ROS domain), and a live one's lock cannot
be taken.
"""
from __future__ import annotations

import fcntl
import os
from pathlib import Path

SHM_DIR = Path("/dev/shm")
PREFIX = "fastrtps_"
LOCK_SUFFIXES = ("_el", "_sl")


def mapped_segments(pid: int) -> set:
    """Names of the Fast DDS files in /dev/shm that process `pid` has mapped (empty if it is gone)."""
    out = set()
    try:
        with open(f"/proc/{pid}/maps") as f:
            for line in f:
                i = line.find(str(SHM_DIR) + "/" + PREFIX)
                if i >= 0:
                    out.add(line[i + len(str(SHM_DIR)) + 1:].split()[0])
    except OSError:
        pass
    return out


def _unowned(path: Path) -> bool:
    """True when no process holds the lock file `path` (it could be locked exclusively here)."""
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        return False
    else:
        fcntl.flock(fd, fcntl.LOCK_UN)
        return True
    finally:
        os.close(fd)


def is_dead(name: str, shm_dir: Path = SHM_DIR) -> bool:
    """A segment whose lock files are held by no process. A port (``fastrtps_port<N>``) whose listener's lock
    file is gone is dead too (Fast DDS's surviving processes drop a dead listener's lock, not the port); a
    participant's segment without a lock file is not judged."""
    locks = [shm_dir / (name + s) for s in LOCK_SUFFIXES if (shm_dir / (name + s)).exists()]
    if not locks:
        return name.startswith(PREFIX + "port") and (shm_dir / name).exists()
    return all(_unowned(p) for p in locks)


def remove_dead(names, shm_dir: Path = SHM_DIR) -> list:
    """Remove the segments among `names` that are dead, with their lock files and port mutex; returns the
    files removed."""
    removed = []
    for name in sorted(set(names)):
        if name.endswith(LOCK_SUFFIXES) or not is_dead(name, shm_dir):
            continue
        for f in [name] + [name + s for s in LOCK_SUFFIXES] + [f"sem.{name}_mutex"]:
            try:
                (shm_dir / f).unlink()
                removed.append(f)
            except FileNotFoundError:
                pass
    return removed
