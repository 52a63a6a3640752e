"""Benchmark: the virtual sensors and navigation filters alone, per exchange step, in one process.

    python bench/bench_sensor_model.py [--seconds 60] [--against REV]

Flies the first ``--seconds`` of the default mission in process and times, per step, the sensor model
(``SensorModel.step``), inside it the navigation filters (``Navigator.step``) and the IMU
(``SensorModel.imu_samples``). ``--against REV`` times the rocket_virtual_sensor package of git revision
REV the same way in a second process, on the same states, first, so the two are side by side.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "ros2_ws/src/rocket_bringup/config/ad_astra_ii.yaml"
PACKAGE = "ros2_ws/src/rocket_virtual_sensor/rocket_virtual_sensor"


def measure(seconds: float) -> dict:
    import rocket_virtual_sensor.model as vm
    import rocket_virtual_sensor.navigation as nv
    from rocket_bringup.inprocess import run_inprocess
    from rocket_core.config import load_config
    from rocket_core.config_tools import derived_config
    acc = {"sensor model": 0.0, "navigation filters": 0.0, "IMU": 0.0}

    def timed(cls, name, key):
        f = getattr(cls, name)

        def g(*a, **k):
            t = time.perf_counter()
            try:
                return f(*a, **k)
            finally:
                acc[key] += time.perf_counter() - t
        setattr(cls, name, g)
    timed(vm.SensorModel, "step", "sensor model")
    timed(nv.Navigator, "step", "navigation filters")
    timed(vm.SensorModel, "imu_samples", "IMU")
    with tempfile.TemporaryDirectory() as tmp:
        cfg = load_config(derived_config(CONFIG, Path(tmp) / "m.yaml", {"mission.max_time_s": seconds}))
    res = run_inprocess(cfg, sensors=True)
    return {k: 1e6 * v / len(res.t) for k, v in acc.items()} | {"steps": len(res.t), "package": vm.__file__}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--against", help="git revision whose rocket_virtual_sensor is timed alongside")
    ap.add_argument("--json", action="store_true", help=argparse.SUPPRESS)     # the child's output
    a = ap.parse_args()
    if a.json:
        print(json.dumps(measure(a.seconds)))
        return 0
    runs = {}
    with tempfile.TemporaryDirectory() as tmp:
        if a.against:
            pkg = Path(tmp) / "rocket_virtual_sensor"
            pkg.mkdir()
            names = subprocess.run(["git", "ls-tree", "--name-only", f"{a.against}:{PACKAGE}"], cwd=ROOT,
                                   capture_output=True, text=True, check=True).stdout.split()
            for n in names:
                (pkg / n).write_bytes(subprocess.run(["git", "show", f"{a.against}:{PACKAGE}/{n}"], cwd=ROOT,
                                                     capture_output=True, check=True).stdout)
            env = dict(os.environ, PYTHONPATH=f"{tmp}:{os.environ.get('PYTHONPATH', '')}")
            out = subprocess.run([sys.executable, __file__, "--seconds", str(a.seconds), "--json"], env=env,
                                 capture_output=True, text=True, check=True).stdout
            runs[a.against] = json.loads(out.strip().splitlines()[-1])
        out = subprocess.run([sys.executable, __file__, "--seconds", str(a.seconds), "--json"],
                             capture_output=True, text=True, check=True).stdout
        runs["working tree"] = json.loads(out.strip().splitlines()[-1])
    keys = ("sensor model", "navigation filters", "IMU")
    print(f"first {a.seconds:g} s of the default mission, us per exchange step ({runs['working tree']['steps']} steps)")
    print(f"{'code':<16}" + "".join(f"{k:>20}" for k in keys))
    for name, r in runs.items():
        print(f"{name:<16}" + "".join(f"{r[k]:>20.0f}" for k in keys))
    return 0


if __name__ == "__main__":
    sys.exit(main())
