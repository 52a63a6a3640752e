"""Benchmark: CPU per lockstep step of each node process (where the graph's time goes).

    python bench/bench_node_cpu.py

Flies the default mission through the graph for 5 s and for 45 s of sim time and divides
the difference of each process's CPU time (logged by every node at exit: process total
and main thread) by the 4000 extra steps, so start-up cost cancels out.
"""
from __future__ import annotations

import sys
import tempfile
from pathlib import Path

from bench_runtime import CONFIG, NODES, node_cpu


def main() -> int:
    from rocket_bringup.launcher import run_graph
    from rocket_core.config_tools import derived_config
    with tempfile.TemporaryDirectory() as tmp:
        runs = {}
        for t_end in (5.0, 45.0):
            name = f"cpu{int(t_end)}"
            cfg = derived_config(CONFIG, Path(tmp) / f"{name}.yaml", {"mission.max_time_s": t_end,
                                                                       "mission.name": name})
            res = run_graph(cfg, runs_dir=tmp, domain_id=131)
            if res.code != 0:
                raise SystemExit(res.message)
            runs[t_end] = node_cpu(res.run_dir)
    steps = 4000
    total = 0.0
    print(f"{'node':<16}{'process us/step':>18}{'main thread us/step':>22}")
    for n in NODES:
        p = 1e6 * (runs[45.0][n][0] - runs[5.0][n][0]) / steps
        m = 1e6 * (runs[45.0][n][1] - runs[5.0][n][1]) / steps
        total += p
        print(f"{n:<16}{p:>18.0f}{m:>22.0f}")
    print(f"{'all':<16}{total:>18.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
