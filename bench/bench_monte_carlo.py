"""Monte Carlo benchmark: the twin's batch runner beside RocketPy 1.13, side by side in one run.

    make bench-mc        (or: python bench/bench_monte_carlo.py [--flights 100 1000] [--rocketpy-loop 100]
                              [--rocketpy-mc 100] [--workers 2])

The twin: warm-up (numba compile into an empty cache, and the load from the disk cache, each
in a fresh process), one nominal flight to touchdown after warm-up (median of 3), and the
Monte Carlo of the default mission (Table 6) on a Dask LocalCluster for each --flights (worker
threads, the default; and for the smallest --flights also worker processes), wall time from the
first draw to the last result; the one-off cluster start (workers up, imports, model built,
kernel loaded from the cache) is reported on its own, and the rate with it counted. RocketPy (its own
venv, .venv-bench from requirements/bench.txt, made on first use): the same vehicle exported
from the twin's models (bench/rocketpy_side.py), one Flight (median of 3), a plain loop of
Flights with Table 6 drawn, and its MonteCarlo class. Results: bench/results/monte_carlo.json.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "ros2_ws" / "src" / "rocket_bringup" / "config" / "ad_astra_ii.yaml"
BENCH_VENV = ROOT / ".venv-bench"


def export_vehicle(cfg, path: Path):
    """The vehicle as RocketPy needs it, from the twin's own built models."""
    from rocket_aero.model import AeroModel
    from rocket_dynamics.mass import combine
    from rocket_dynamics.model import DynamicsModel
    dyn = DynamicsModel.from_config(cfg)
    aero = AeroModel.from_config(cfg, dyn.mass)
    v, m = cfg.vehicle, cfg.vehicle.motor
    parts = [p for p in dyn.mass.breakdown() if p.name != "motor_hardware"]
    mp = combine(parts)
    motor = dyn.motor
    hw = motor.hardware_mass_kg
    length = v.length_m
    ro, ri, gl = m.grain_outer_radius_m, m.grain_initial_inner_radius_m, m.grain_length_m
    drag = {on: [[float(mach), float(aero.coefficients(mach, 0.0, 0.0, dyn.mass.at(0).mass, on).ca)]
                 for mach in cfg.aero.mach_points] for on in (False, True)}
    spec = {
        "max_time_s": 600.0,
        "site": {"latitude_deg": cfg.launch.latitude_deg, "longitude_deg": cfg.launch.longitude_deg,
                 "altitude_m": cfg.launch.altitude_m, "elevation_deg": cfg.launch.elevation_deg,
                 "azimuth_deg": cfg.launch.azimuth_deg, "rail_length_m": cfg.launch.rail_length_m},
        "motor": {"thrust_curve": [[t, f] for t, f in zip(motor.time_s, motor.thrust_n)], "dry_mass_kg": hw,
                  "dry_inertia": [hw * (0.5 * m.case_radius_m ** 2 + gl ** 2 / 12.0)] * 2 + [hw * m.case_radius_m ** 2],
                  "nozzle_radius_m": 0.03, "grain_outer_radius_m": ro, "grain_inner_radius_m": ri,
                  "grain_length_m": gl,
                  "grain_density_kgpm3": motor.propellant_mass_kg / (math.pi * (ro * ro - ri * ri) * gl),
                  "grain_cg_from_nozzle_m": length - m.position_from_nose_m,
                  "dry_cg_from_nozzle_m": length - m.position_from_nose_m},
        "rocket": {"radius_m": v.body.diameter_m / 2, "mass_kg": mp.mass, "inertia": [mp.iyy, mp.iyy, mp.ixx],
                   "cg_from_nose_m": mp.x_cg, "power_off_drag": drag[False], "power_on_drag": drag[True],
                   "nozzle_from_nose_m": length, "nose_length_m": v.nose.length_m,
                   "fins": {"count": v.fins.count, "root_chord_m": v.fins.root_chord_m,
                            "tip_chord_m": v.fins.tip_chord_m, "span_m": v.fins.span_m,
                            "position_m": v.fins.root_leading_edge_from_nose_m,
                            "sweep_length_m": v.fins.sweep_length_m},
                   "tail_length_m": v.boattail.length_m, "tail_bottom_radius_m": v.boattail.aft_diameter_m / 2,
                   "tail_position_m": v.nose.length_m + v.body.length_m, "rail_buttons_m": [1.5, 2.6]},
        "parachutes": [{"name": n, "cd_s_m2": c.cd0 * math.pi * c.diameter_m ** 2 / 4.0, "trigger": c.trigger,
                        "altitude_m": c.deploy_altitude_m, "lag_s": c.deploy_delay_s}
                       for n, c in (("drogue", cfg.recovery.drogue), ("main", cfg.recovery.main)) if c is not None],
    }
    path.write_text(json.dumps(spec, indent=1))
    return spec


def ensure_bench_venv():
    py = BENCH_VENV / "bin" / "python"
    if not py.exists():
        subprocess.run([sys.executable, "-m", "venv", str(BENCH_VENV)], check=True)
        subprocess.run([str(py), "-m", "pip", "install", "-q", "-r", str(ROOT / "requirements" / "bench.txt")],
                       check=True)
    return py


WARM = ("import time, sys; t0 = time.perf_counter(); from rocket_core.config import load_config; "
        "from rocket_bringup.batch.params import BatchModel, warm_up; m = BatchModel(load_config(sys.argv[1])); "
        "print(warm_up(m))")


def twin_warm_up() -> dict:
    """Compile into an empty cache, then load from it, each in a fresh process (seconds)."""
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, ROCKET_TWIN_CACHE=cache)
        out = {}
        for key in ("compile_s", "cache_load_s"):
            p = subprocess.run([sys.executable, "-c", WARM, str(CONFIG)], env=env, capture_output=True, text=True,
                               check=True)
            out[key] = float(p.stdout.strip().splitlines()[-1])
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--flights", type=int, nargs="+", default=[100, 1000])
    ap.add_argument("--rocketpy-loop", type=int, default=100)
    ap.add_argument("--rocketpy-mc", type=int, default=100)
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "monte_carlo.json")
    args = ap.parse_args()
    from rocket_bringup.batch import engine
    from rocket_bringup.batch.params import BatchModel, results_table, warm_up
    from rocket_core.config import load_config
    cfg = load_config(CONFIG)
    result = {"machine": {"cpus": os.cpu_count(), "date": time.strftime("%Y-%m-%d")},
              "command": "python bench/bench_monte_carlo.py " + " ".join(sys.argv[1:])}
    # RocketPy first, so that both sides run on the same machine in one run
    spec_path = Path(tempfile.mkdtemp()) / "vehicle.json"
    export_vehicle(cfg, spec_path)
    rp_out = spec_path.with_name("rocketpy.json")
    py = ensure_bench_venv()
    subprocess.run([str(py), str(ROOT / "bench" / "rocketpy_side.py"), str(spec_path), str(rp_out),
                    str(args.rocketpy_loop), str(args.rocketpy_mc)], check=True, stdout=subprocess.DEVNULL)
    result["rocketpy"] = json.loads(rp_out.read_text())
    twin = {"warm_up": twin_warm_up()}
    model = BatchModel(cfg)
    warm_up(model)
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        out = model.run(model.nominal_draws(1))
        times.append(time.perf_counter() - t0)
    nom = results_table(out)
    twin["one_flight_s"] = statistics.median(times)
    twin["one_flight_runs_s"] = times
    twin["nominal"] = {"apogee_m": float(nom["apogee_m"][0]), "max_speed_mps": float(nom["max_speed_mps"][0]),
                       "touchdown_time_s": float(nom["touchdown_time_s"][0])}
    twin["monte_carlo"] = {}
    runs = [(str(n), n, False) for n in args.flights] + [(f"{min(args.flights)}_processes", min(args.flights), True)]
    for key, n, processes in runs:
        run = engine.run_monte_carlo(cfg, flights=n, workers=args.workers, progress=False, processes=processes)
        ok = run.results["status"] == 0
        start = run.meta["cluster_start_s"]
        twin["monte_carlo"][key] = {"flights": n, "workers": run.workers, "processes": processes, "wall_s": run.wall_s,
                                       "flights_per_s": n / run.wall_s, "cluster_start_s": start,
                                       "flights_per_s_with_cluster_start": n / (run.wall_s + start),
                                       "ok": int(ok.sum()),
                                       "apogee_mean_m": float(run.results["apogee_m"][ok].mean()),
                                       "apogee_std_m": float(run.results["apogee_m"][ok].std(ddof=1))}
    result["twin"] = twin
    rp = result["rocketpy"]
    ratios = {"one_flight_rocketpy_over_twin": rp["one_flight_s"] / twin["one_flight_s"]}
    for n, mc in twin["monte_carlo"].items():
        ratios[f"mc{n}_over_rocketpy_loop"] = mc["flights_per_s"] / rp["plain_loop"]["flights_per_s"]
        ratios[f"mc{n}_with_cluster_start_over_rocketpy_loop"] = (mc["flights_per_s_with_cluster_start"]
                                                                 / rp["plain_loop"]["flights_per_s"])
        if "montecarlo_class" in rp:
            ratios[f"mc{n}_over_rocketpy_montecarlo"] = mc["flights_per_s"] / rp["montecarlo_class"]["flights_per_s"]
    result["ratios"] = ratios
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2))
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
