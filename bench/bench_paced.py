"""Paced mode benchmark: the /clock cadence at R = 1 and the wall time at R = 2, through the node graph.

    make bench-paced      (or: python bench/bench_paced.py [--seconds 60])

A flight segment of --seconds (default 60 s: rail, boost, coast, apogee and the drogue) flies
through the full graph (six nodes, every sensor, the recorder) three times: as fast as
possible, paced at R = 1 and at R = 2. At R = 1 a separate subscriber process (plain rclpy,
the /clock QoS of the schedule) stamps every /clock message on arrival with the monotonic
clock; the intervals between consecutive ones give the cadence (median, 99th percentile,
max). The late steps are the dynamics node's own count (in /lockstep/status, read back from
the MCAP); the wall time of a run is the dynamics node's, from step 0 to the last step (its
last progress line). Results: bench/results/paced.json.
"""
from __future__ import annotations

import argparse
import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "ros2_ws" / "src" / "rocket_bringup" / "config" / "ad_astra_ii.yaml"

LISTENER = r"""
import json, signal, sys, time
import rclpy
from rclpy.node import Node
from rosgraph_msgs.msg import Clock
from rocket_core.ros.qos import topic_profile
rclpy.init()
node = Node("clock_listener")
got = []
node.create_subscription(Clock, "/clock", lambda m: got.append((time.monotonic(), m.clock.sec + m.clock.nanosec * 1e-9)),
                         topic_profile("clock"))
stop = []
signal.signal(signal.SIGTERM, lambda *a: stop.append(1))
print("listening", flush=True)
while not stop:
    rclpy.spin_once(node, timeout_sec=0.1)
json.dump(got, open(sys.argv[1], "w"))
"""


def last_progress(run_dir: Path) -> dict:
    from rocket_core.pacing import parse_progress
    return parse_progress((run_dir / "logs" / "dynamics.log").read_text(errors="replace"))


def fly(cfg_path: Path, runs: Path, name: str, domain: int) -> dict:
    from rocket_bringup.flight_from_mcap import flight_from_mcap
    from rocket_bringup.launcher import run_graph
    res = run_graph(cfg_path, name=name, runs_dir=str(runs), domain_id=domain, quiet=True)
    if res.code != 0:
        raise SystemExit(f"{name}: {res.message}")
    p = last_progress(res.run_dir)
    f = flight_from_mcap(res.mcap)
    return {"sim_s": p["t_s"], "lockstep_wall_s": p["wall_s"], "real_time_factor_achieved": p["rtf"],
            "late_steps": f.late_steps, "max_lateness_ms": f.max_lateness_s * 1e3 if f.late_steps >= 0 else None,
            "run_wall_s": res.wall_s}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "paced.json")
    args = ap.parse_args()
    from rocket_core.config_tools import derived_config
    tmp = Path(tempfile.mkdtemp())
    out = {"machine": {"cpus": os.cpu_count(), "date": time.strftime("%Y-%m-%d")},
           "command": "python bench/bench_paced.py " + " ".join(sys.argv[1:]), "segment_s": args.seconds}
    cfgs = {}
    for key, r in (("fast", None), ("r1", 1.0), ("r2", 2.0)):
        over = {"mission.max_time_s": args.seconds, "mission.name": f"paced_{key}"}
        if r is not None:
            over["mission.real_time_factor"] = r
        cfgs[key] = derived_config(CONFIG, tmp / f"{key}.yaml", over)
    out["fast"] = fly(cfgs["fast"], tmp / "runs", "fast", 171)
    # R = 1 with the separate listener on the same domain
    arrivals = tmp / "arrivals.json"
    env = dict(os.environ, ROS_DOMAIN_ID="172", ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    lis = subprocess.Popen([sys.executable, "-c", LISTENER, str(arrivals)], env=env, stdout=subprocess.PIPE, text=True)
    lis.stdout.readline()
    out["r1"] = fly(cfgs["r1"], tmp / "runs", "r1", 172)
    lis.send_signal(signal.SIGTERM)
    lis.wait(timeout=30)
    got = json.loads(arrivals.read_text())
    got = [g for g in got if g[1] > 0.0]                      # from step 1: step 0 waits for the start-up
    dts = [(b[0] - a[0]) * 1e3 for a, b in zip(got, got[1:])]
    q = statistics.quantiles(dts, n=100)
    out["r1"]["clock_interval_ms"] = {"messages": len(got), "median": statistics.median(dts), "p1": q[0],
                                      "p99": q[98], "max": max(dts), "min": min(dts)}
    out["r2"] = fly(cfgs["r2"], tmp / "runs", "r2", 173)
    out["r2"]["wall_over_half_sim"] = out["r2"]["lockstep_wall_s"] / (out["r2"]["sim_s"] / 2.0)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(out, indent=2))
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
