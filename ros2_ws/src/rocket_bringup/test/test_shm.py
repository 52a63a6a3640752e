"""Which Fast DDS shared-memory files are dead, and that only the dead among a run's own are removed."""
import fcntl
import mmap
import os

from rocket_bringup import shm


def _segment(d, name, with_lock=True):
    (d / name).write_bytes(b"\0" * 4096)
    if with_lock:
        (d / (name + "_el")).write_bytes(b"")


def test_a_held_lock_is_alive_a_free_one_dead_and_only_dead_own_files_go(tmp_path):
    _segment(tmp_path, "fastrtps_aaaa")                 # its owner is gone: the lock is free
    _segment(tmp_path, "fastrtps_bbbb")                 # alive: its lock is held (here, as a live owner does)
    _segment(tmp_path, "fastrtps_port7411")             # a dead port and its mutex
    (tmp_path / "sem.fastrtps_port7411_mutex").write_bytes(b"")
    _segment(tmp_path, "fastrtps_cccc", with_lock=False)  # no lock file: not judged
    _segment(tmp_path, "fastrtps_dddd")                 # dead, but not this run's
    _segment(tmp_path, "fastrtps_port7413", with_lock=False)   # a port whose listener's lock is gone: dead
    (tmp_path / "sem.fastrtps_port7413_mutex").write_bytes(b"")
    fd = os.open(tmp_path / "fastrtps_bbbb_el", os.O_RDONLY)
    fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    try:
        assert shm.is_dead("fastrtps_aaaa", tmp_path) and not shm.is_dead("fastrtps_bbbb", tmp_path)
        assert not shm.is_dead("fastrtps_cccc", tmp_path)
        assert shm.is_dead("fastrtps_port7413", tmp_path)
        own = {"fastrtps_aaaa", "fastrtps_bbbb", "fastrtps_port7411", "fastrtps_cccc", "fastrtps_port7413"}
        removed = shm.remove_dead(own, tmp_path)
    finally:
        os.close(fd)
    assert sorted(removed) == ["fastrtps_aaaa", "fastrtps_aaaa_el", "fastrtps_port7411", "fastrtps_port7411_el",
                               "fastrtps_port7413", "sem.fastrtps_port7411_mutex", "sem.fastrtps_port7413_mutex"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fastrtps_bbbb", "fastrtps_bbbb_el", "fastrtps_cccc",
                                                          "fastrtps_dddd", "fastrtps_dddd_el"]


def test_the_files_a_process_has_mapped_are_found_in_its_maps():
    name = f"fastrtps_test{os.getpid():x}"
    path = shm.SHM_DIR / name
    path.write_bytes(b"\0" * 4096)
    try:
        with open(path, "r+b") as f, mmap.mmap(f.fileno(), 4096):
            assert name in shm.mapped_segments(os.getpid())
        assert name not in shm.mapped_segments(os.getpid())
        assert shm.mapped_segments(2 ** 22 + 12345) == set()       # no such process
    finally:
        path.unlink()
