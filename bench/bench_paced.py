"""Paced mode benchmark: the /clock cadence at R = 1 and the wall time at R = 2, through the node graph.

    make bench-paced      (or: python bench/bench_paced.py [--seconds 60] [--rt-priority 50])

A flight segment of --seconds (default 60 s: rail, boost, coast, apogee and the drogue) flies
through the full graph (six nodes, every sensor, the recorder): as fast as possible, then paced
at R = 1 and at R = 2, each paced run once with every node in the kernel's fair class (the
default) and once with the lockstep's critical path under SCHED_FIFO (``--real-time-priority``,
when this user may take it). At R = 1 two separate subscriber processes (plain rclpy, the /clock
QoS of the schedule) stamp every /clock message on arrival with the monotonic clock: one in the
fair class, as an ordinary process, and one under SCHED_FIFO above the graph (``chrt -f``), as a
stack in the loop on a real-time machine runs; the intervals between consecutive messages give
the cadence (median, 99th percentile, max). The late steps are the dynamics node's own count
(in /lockstep/status, read back from the MCAP); the wall time of a run is the dynamics node's,
from step 0 to the last step (its last progress line). Results: bench/results/paced.json.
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


def cadence(path: Path) -> dict:
    got = [g for g in json.loads(path.read_text()) if g[1] > 0.0]   # from step 1: step 0 waits for the start-up
    dts = [(b[0] - a[0]) * 1e3 for a, b in zip(got, got[1:])]
    q = statistics.quantiles(dts, n=100)
    return {"messages": len(got), "median": statistics.median(dts), "p1": q[0], "p99": q[98], "max": max(dts),
            "min": min(dts)}


def rt_allowed(priority: int) -> bool:
    from rocket_bringup.launcher import check_rt_priority
    from rocket_core.config_base import ConfigError
    try:
        check_rt_priority(priority)
        return True
    except ConfigError as exc:
        print(f"SCHED_FIFO runs left out: {exc}", file=sys.stderr)
        return False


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
    ap.add_argument("--rt-priority", type=int, default=50, help="the graph's SCHED_FIFO priority (listener: +10)")
    ap.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "paced.json")
    args = ap.parse_args()
    from rocket_core.config_tools import derived_config
    tmp = Path(tempfile.mkdtemp())
    rt = rt_allowed(args.rt_priority + 10)
    out = {"machine": {"cpus": os.cpu_count(), "date": time.strftime("%Y-%m-%d")},
           "command": "python bench/bench_paced.py " + " ".join(sys.argv[1:]), "segment_s": args.seconds,
           "rt_priority": args.rt_priority if rt else None}
    runs = [("fast", None, 0), ("r1", 1.0, 0), ("r2", 2.0, 0)]
    if rt:
        runs += [("r1_fifo", 1.0, args.rt_priority), ("r2_fifo", 2.0, args.rt_priority)]
    for domain, (key, r, prio) in enumerate(runs, start=171):
        over = {"mission.max_time_s": args.seconds, "mission.name": f"paced_{key}"}
        if r is not None:
            over.update({"mission.real_time_factor": r, "mission.real_time_priority": prio})
        cfg = derived_config(CONFIG, tmp / f"{key}.yaml", over)
        listeners = {}
        if r == 1.0:       # two separate subscribers on the run's domain: fair class, and SCHED_FIFO when allowed
            env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
            kinds = {"fair": []} | ({"fifo": ["chrt", "-f", str(args.rt_priority + 10)]} if rt else {})
            for kind, prefix in kinds.items():
                path = tmp / f"{key}_{kind}.json"
                lis = subprocess.Popen(prefix + [sys.executable, "-c", LISTENER, str(path)], env=env,
                                       stdout=subprocess.PIPE, text=True)
                lis.stdout.readline()
                listeners[kind] = (lis, path)
        os.sync()          # the previous run's recording is on disk: its write-back does not stall this run's start
        out[key] = fly(cfg, tmp / "runs", key, domain)
        for kind, (lis, path) in listeners.items():
            lis.send_signal(signal.SIGTERM)
            lis.wait(timeout=30)
            out[key][f"clock_interval_ms_{kind}_listener"] = cadence(path)
        if r == 2.0:
            out[key]["wall_over_half_sim"] = out[key]["lockstep_wall_s"] / (out[key]["sim_s"] / 2.0)
        print(key, json.dumps(out[key]), flush=True)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(out, indent=2))
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
