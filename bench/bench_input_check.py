"""Benchmark: what the input check (rocket_core.ros.guard) costs per message, beside decoding it.

    python bench/bench_input_check.py [--seconds 3]

Serialises the per-step inputs (state, environment, aero loads, recovery loads) of the first ``--seconds``
of the default mission as the producers do, then times, per message, the codec's decode alone and the
check's ``take`` (decode, sequence, stamp, finite and bounded floats): medians of 7 repeats of 20 passes.
Writes bench/results/input_check.json.
"""
from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import timeit
from datetime import date
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "ros2_ws/src/rocket_bringup/config/ad_astra_ii.yaml"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seconds", type=float, default=3.0)
    args = ap.parse_args()
    from rocket_bringup.inprocess import serialised_inputs
    from rocket_core.config import load_config
    from rocket_core.config_tools import derived_config
    from rocket_core.ros import conversions as cv
    from rocket_core.ros.guard import InputCheck
    with tempfile.TemporaryDirectory() as tmp:
        cfg = load_config(derived_config(CONFIG, Path(tmp) / "c.yaml", {"mission.max_time_s": args.seconds}))
    out = serialised_inputs(cfg)
    res = {"date": date.today().isoformat(), "command": "python bench/bench_input_check.py", "us_per_message": {}}
    for key, msgs in out.items():
        codec = cv.READERS[key][0]

        def decode():
            for d in msgs:
                codec.decode(d)

        def take():
            c = InputCheck(key, cfg.mission.exchange_step_s)
            for d in msgs:
                c.take(d)
        n = 20 * len(msgs)
        a = statistics.median(timeit.repeat(decode, number=20, repeat=7)) / n * 1e6
        b = statistics.median(timeit.repeat(take, number=20, repeat=7)) / n * 1e6
        res["us_per_message"][key] = {"decode": round(a, 2), "decode_and_check": round(b, 2), "check": round(b - a, 2)}
        print(f"{key:15s} decode {a:5.2f} us   decode + check {b:5.2f} us   the check {b - a:5.2f} us")
    (ROOT / "bench" / "results" / "input_check.json").write_text(json.dumps(res, indent=1) + "\n")


if __name__ == "__main__":
    main()
