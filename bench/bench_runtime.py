"""Benchmark: real-time factor of the node graph in lockstep with the CPU per step of each node,
the same against the transport floor (the six processes exchanging the same messages with no
physics, bench/floor_nodes.py), wall time of the in-process runner, and the co-simulation error of
each exchange scheme against the monolithic reference.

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


NODES = ("dynamics", "environment", "aero", "recovery", "virtual_sensor", "recorder")
CPU_RE = re.compile(r"cpu user ([0-9.]+) s sys ([0-9.]+) s \(main thread ([0-9.]+) s\)")


def node_cpu(run_dir: Path) -> dict:
    """(process: user + sys, main thread) CPU seconds of each node, from the line every node logs at exit."""
    out = {}
    for n in NODES:
        m = CPU_RE.search((run_dir / "logs" / f"{n}.log").read_text(errors="replace"))
        out[n] = (float(m.group(1)) + float(m.group(2)), float(m.group(3)))
    return out


def _graph_row(res, label: str):
    from rocket_bringup.flight_from_mcap import flight_from_mcap
    if res.code != 0:
        raise SystemExit(f"{label} run failed: {res.message}")
    sim = flight_from_mcap(res.mcap).t[-1]
    ls = lockstep_seconds(res.run_dir / "logs" / "dynamics.log")
    steps = int(round(sim / 0.01)) + 1
    cpu = {n: process for n, (process, _) in node_cpu(res.run_dir).items()}
    row = {"sim_s": sim, "wall_total_s": res.wall_s, "wall_lockstep_s": ls, "rtf_lockstep": sim / ls,
           "rtf_total": sim / res.wall_s, "steps": steps, "us_per_step": 1e6 * ls / steps,
           "cpu_us_per_step": {n: 1e6 * c / steps for n, c in cpu.items()},
           "cpu_us_per_step_all": 1e6 * sum(cpu.values()) / steps}
    print(f"  {label}: {sim:.2f} s simulated, lockstep {ls:.1f} s wall -> {sim / ls:.2f}x real time "
          f"({row['us_per_step']:.0f} us per step; CPU of all nodes {row['cpu_us_per_step_all']:.0f} us per step)",
          flush=True)
    return row


def bench_graph(repeats: int, tmp: Path):
    """The default mission through the node graph, then the transport floor replaying its recording,
    alternated so that both see the same machine."""
    from rocket_bringup.launcher import run_graph
    graph, floor = [], []
    recording = None
    for i in range(repeats):
        res = run_graph(CONFIG, name=f"bench{i}", runs_dir=str(tmp), domain_id=191 + i, quiet=True)
        graph.append(_graph_row(res, f"graph run {i}"))
        recording = recording or res.mcap
        res = run_graph(CONFIG, name=f"floor{i}", runs_dir=str(tmp), domain_id=201 + i, quiet=True,
                        node_command=lambda name: [sys.executable, str(ROOT / "bench" / "floor_nodes.py"), name],
                        env={"ROCKET_TWIN_FLOOR_MCAP": str(recording)})
        floor.append(_graph_row(res, f"floor run {i}"))
    return graph, floor


def _median_row(rows):
    return {"rtf_lockstep": statistics.median(r["rtf_lockstep"] for r in rows),
            "rtf_total": statistics.median(r["rtf_total"] for r in rows),
            "us_per_step": statistics.median(r["us_per_step"] for r in rows),
            "cpu_us_per_step": {n: statistics.median(r["cpu_us_per_step"][n] for r in rows) for n in NODES},
            "cpu_us_per_step_all": statistics.median(r["cpu_us_per_step_all"] for r in rows)}


def print_table(g, f):
    print(f"\n{'':<18}{'graph':>12}{'transport floor':>18}")
    print(f"{'real-time factor':<18}{g['rtf_lockstep']:>11.2f}x{f['rtf_lockstep']:>17.2f}x")
    print(f"{'wall us / step':<18}{g['us_per_step']:>12.0f}{f['us_per_step']:>18.0f}")
    for n in NODES:
        print(f"{'CPU ' + n:<18}{g['cpu_us_per_step'][n]:>12.0f}{f['cpu_us_per_step'][n]:>18.0f}")
    print(f"{'CPU all nodes':<18}{g['cpu_us_per_step_all']:>12.0f}{f['cpu_us_per_step_all']:>18.0f}")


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
            rows, floor = bench_graph(args.repeats, Path(tmp))
        result["graph"] = {"runs": rows, "median": _median_row(rows)}
        result["transport_floor"] = {
            "what": "the same six node processes, topics, QoS, raw CDR and recorder, each publishing per step "
                    "the bytes its real counterpart published in the graph run's recording (bench/floor_nodes.py): "
                    "no physics",
            "runs": floor, "median": _median_row(floor)}
        g, f = result["graph"]["median"], result["transport_floor"]["median"]
        print(f"graph median: {g['rtf_lockstep']:.2f}x real time in lockstep ({g['us_per_step']:.0f} us per "
              f"step), {g['rtf_total']:.2f}x end to end; transport floor {f['rtf_lockstep']:.2f}x "
              f"({f['us_per_step']:.0f} us per step)")
        print_table(g, f)
        print("(CPU per step: each process's CPU over the whole run, start-up included, / steps)")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
