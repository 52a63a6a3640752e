"""Random streams: one per process and node, from the mission seed (numpy SeedSequence).

Streams are keyed by name, never by worker or wall clock, so the same config and seed
give the same samples in the node graph and in the in-process runner.
"""
from __future__ import annotations

import zlib

import numpy as np


def stream(seed: int, name: str, run: int = 0) -> np.random.Generator:
    """Generator for the process `name` (e.g. 'virtual_sensor/imu') of Monte Carlo run `run`."""
    key = (run, zlib.crc32(name.encode("utf-8")))
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=key)))
