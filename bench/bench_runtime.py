"""Benchmark: real-time factor of the node graph in lockstep, wall time of the in-process
runner, and the co-simulation error of each exchange scheme against the monolithic reference.

    make bench                       # = python bench/bench_runtime.py
    python bench/bench_runtime.py --repeats 3 --out bench/results/runtime.json

Medians over the repeats; the machine is shared and noisy, so ratios measured in the
same run are the figures to compare. Not a test: nothing here asserts.
"""
from __future__ import annotations

import argparse
import json
import platform
import re
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "ros2_ws" / "src" / "rocket_bringup" / "config" / "ad_astra_ii.yaml"


def lockstep_seconds(log: Path) -> float:
    """Wall time between 'starting lockstep' and 'run finished' in the dynamics log."""
    stamps = {}
    for line in log.read_text(errors="replace").splitlines():
        m = re.search(r"\[(\d+\.\d+)\]", line)
        if not m:
            continue
        if "starting lockstep" in line:
            stamps["start"] = float(m.group(1))
        if "run finished" in line:
            stamps["end"] = float(m.group(1))
    return stamps["end"] - stamps["start"]


def bench_graph(repeats: int, tmp: Path):
    from rocket_bringup.flight_from_mcap import flight_from_mcap
    from rocket_bringup.launcher import run_graph
    rows = []
    for i in range(repeats):
        res = run_graph(CONFIG, name=f"bench{i}", runs_dir=str(tmp), domain_id=191 + i)
        if res.code != 0:
            raise SystemExit(f"graph run failed: {res.message}")
        sim = flight_from_mcap(res.mcap).t[-1]
        ls = lockstep_seconds(res.run_dir / "logs" / "dynamics.log")
        rows.append({"sim_s": sim, "wall_total_s": res.wall_s, "wall_lockstep_s": ls, "rtf_lockstep": sim / ls,
                     "rtf_total": sim / res.wall_s, "steps": int(round(sim / 0.01)) + 1})
        print(f"  graph run {i}: {sim:.2f} s simulated, lockstep {ls:.1f} s wall -> {sim / ls:.2f}x real time "
              f"({sim / res.wall_s:.2f}x including start-up and post-processing)", flush=True)
    return rows


def bench_inprocess(repeats: int):
    from rocket_bringup.inprocess import Models, run_inprocess
    from rocket_core.config import load_config
    from rocket_core.results import summarize
    cfg = load_config(CONFIG)
    out = {}
    # with the virtual sensors and the navigation filters (as the graph runs them), and without
    # (rocket-twin fly --no-sensors: the same trajectory)
    for label, mode, sensors in (("lockstep", "lockstep", True), ("lockstep_no_sensors", "lockstep", False),
                                 ("monolithic_no_sensors", "monolithic", False)):
        walls = []
        for _ in range(repeats):
            m = Models(cfg)
            t0 = time.perf_counter()
            r = run_inprocess(cfg, mode=mode, models=m, sensors=sensors)
            walls.append(time.perf_counter() - t0)
        out[label] = {"wall_s": statistics.median(walls), "sim_s": float(r.t[-1]), "steps": len(r.t),
                      "us_per_step": 1e6 * statistics.median(walls) / len(r.t)}
        print(f"  in-process {label}: {statistics.median(walls):.2f} s wall for {r.t[-1]:.1f} s "
              f"({r.t[-1] / statistics.median(walls):.0f}x real time)", flush=True)
    # co-simulation error: each scheme at the default step vs the monolithic reference at 8 sub-steps
    ref_cfg = cfg.model_copy(update={"mission": cfg.mission.model_copy(update={"integration_substeps": 8})})
    ref = summarize(run_inprocess(ref_cfg, mode="monolithic", sensors=False))
    err = {}
    for scheme in ("coefficient_hold", "load_hold"):
        c = cfg.model_copy(update={"mission": cfg.mission.model_copy(update={"co_simulation": scheme})})
        s = summarize(run_inprocess(c, sensors=False))
        err[scheme] = {"apogee_m": s.apogee_m, "apogee_error_m": s.apogee_m - ref.apogee_m,
                       "max_speed_error_mps": s.max_speed_mps - ref.max_speed_mps,
                       "touchdown_time_error_s": s.touchdown_time_s - ref.touchdown_time_s}
        print(f"  scheme {scheme}: apogee error {s.apogee_m - ref.apogee_m:+.3f} m, max speed error "
              f"{s.max_speed_mps - ref.max_speed_mps:+.4f} m/s vs monolithic", flush=True)
    out["co_simulation_error"] = {"reference": "monolithic, 8 RK4 sub-steps per 10 ms", "reference_apogee_m":
                                  ref.apogee_m, **err}
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "runtime.json")
    ap.add_argument("--skip-graph", action="store_true")
    args = ap.parse_args(argv)
    result = {"machine": {"cpus": __import__("os").cpu_count(), "python": platform.python_version(),
                          "platform": platform.platform()},
              "command": "python bench/bench_runtime.py --repeats %d" % args.repeats,
              "date": time.strftime("%Y-%m-%d")}
    print("in-process runner", flush=True)
    result["inprocess"] = bench_inprocess(args.repeats)
    if args.skip_graph and args.out.is_file():
        old = json.loads(args.out.read_text())
        if "graph" in old:                       # keep the last graph measurement
            result["graph"] = old["graph"]
            result["graph_measured_by"] = old.get("graph_measured_by", old.get("command"))
    if not args.skip_graph:
        print("node graph (lockstep, default exchange step 10 ms)", flush=True)
        with tempfile.TemporaryDirectory() as tmp:
            rows = bench_graph(args.repeats, Path(tmp))
        result["graph"] = {"runs": rows,
                           "median_rtf_lockstep": statistics.median(r["rtf_lockstep"] for r in rows),
                           "median_rtf_total": statistics.median(r["rtf_total"] for r in rows),
                           "median_us_per_step": statistics.median(1e6 * r["wall_lockstep_s"] / r["steps"]
                                                                   for r in rows)}
        g = result["graph"]
        print(f"graph median: {g['median_rtf_lockstep']:.2f}x real time in lockstep "
              f"({g['median_us_per_step']:.0f} us per step), {g['median_rtf_total']:.2f}x end to end")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
