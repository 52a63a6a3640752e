"""Benchmark: a sensor dataset of N dispersed flights of the default mission (issue 12, point 6).

    python bench/bench_dataset.py [--flights 100] [--workers W]

Writes the dataset (as ``rocket-twin dataset --flights N``) into a temporary folder and
bench/results/dataset.json: the wall time, flights per hour, each flight's own wall time (median, min,
max), the messages and bytes written, the machine's cores. One run: a 100-flight dataset takes most of
an hour on a 2-core machine.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--flights", type=int, default=100)
    ap.add_argument("--workers", type=int, default=None, help="default: one per core")
    ap.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "dataset.json")
    args = ap.parse_args()
    from rocket_bringup.dataset import write_dataset
    from rocket_core.config import load_config
    cfg = load_config(ROOT / "ros2_ws/src/rocket_bringup/config/ad_astra_ii.yaml")
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        run = write_dataset(cfg, args.flights, Path(tmp) / "ds", workers=args.workers, progress=True)
        wall = time.perf_counter() - t0
        size = sum(f.stat().st_size for f in Path(tmp).rglob("*.mcap"))
    per = [r["wall_s"] for r in run.rows]
    res = {
        "date": time.strftime("%Y-%m-%d"), "command": f"python bench/bench_dataset.py --flights {args.flights}",
        "cores": os.cpu_count(), "workers": run.workers, "flights": len(run.rows),
        "wall_s": round(wall, 1), "flights_per_hour": round(3600 * len(run.rows) / wall, 1),
        "flight_wall_s": {"median": round(statistics.median(per), 1), "min": round(min(per), 1),
                          "max": round(max(per), 1)},
        "messages": sum(r["messages"] for r in run.rows), "mcap_bytes": size,
        "outcomes": {o: sum(r["outcome"] == o for r in run.rows) for o in {r["outcome"] for r in run.rows}},
        "apogee_m": {"min": round(min(r["apogee_m"] for r in run.rows), 1),
                     "max": round(max(r["apogee_m"] for r in run.rows), 1)},
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps(res, indent=2))


if __name__ == "__main__":
    main()
