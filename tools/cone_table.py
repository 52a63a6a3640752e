"""Writes rocket_aero/cone_data.py: the exact cone's C_N,alpha (rocket_aero.cone) on a grid of half-angles
and Mach numbers, for the generator's interpolation (rocket_aero.cone.ConeSlope). Reproduce:

    python tools/cone_table.py            # about 4 minutes on 2 cores

Half-angles 1 to 40 deg every 1 deg; for each, the Mach number at which the flow along the surface turns
supersonic (cone.supersonic_surface_mach) and 24 Mach numbers from it to 12, M = M_s + (12 - M_s) t^2 on t evenly
spaced (denser near M_s)."""
from __future__ import annotations

import math
import sys
from multiprocessing import Pool
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "ros2_ws/src" / p) for p in ("rocket_core", "rocket_aero")]

from rocket_aero import cone  # noqa: E402

DEGREES = [float(d) for d in range(1, 41)]
T = np.linspace(0.0, 1.0, 24)


def row(deg):
    delta = math.radians(deg)
    bottom = cone.supersonic_surface_mach(delta)
    machs = bottom + (cone.TOP_MACH - bottom) * T ** 2
    return deg, bottom, [cone.exact_cone_normal_force_slope(float(m), delta) for m in machs]


def main():
    with Pool(2) as pool:
        rows = pool.map(row, DEGREES)
    path = ROOT / "ros2_ws/src/rocket_aero/rocket_aero/cone_data.py"
    lines = ['"""The exact cone\'s C_N,alpha [1/rad, on the base area, alpha -> 0] on a grid (rocket_aero.cone: Taylor-Maccoll',
             "flow and Stone's first-order perturbation). Written by python tools/cone_table.py; do not edit.", '"""',
             f"HALF_ANGLE_DEG = {DEGREES}",
             f"T = {[round(float(t), 12) for t in T]}          # M = M_s + (TOP - M_s) t^2",
             f"TOP_MACH = {cone.TOP_MACH}",
             "SUPERSONIC_SURFACE_MACH = [" + ", ".join(f"{b:.8f}" for _, b, _ in rows) + "]",
             "CN_ALPHA = ["]
    lines += ["    [" + ", ".join(f"{c:.7f}" for c in cs) + "]," for _, _, cs in rows]
    lines.append("]")
    path.write_text("\n".join(lines) + "\n")
    print(f"wrote {path}: {len(DEGREES)} half-angles x {len(T)} Mach numbers")


if __name__ == "__main__":
    main()
