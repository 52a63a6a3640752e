"""The fins' normal-force slope across Mach 1 for random planforms (issue 15: "for any planform").

    python bench/fin_planform_sweep.py [N] [SEED]     # default 3000 planforms, seed 5

Draws N fins (root chord 0.5 to 3, span 0.2 to 3, tip chord 0 or 0.05 to 1.2 root chords, leading edge's sweep
length -0.5 to 2.5 root chords, flat plate, wedge, double wedge or biconvex at 2 % of the root chord) and
reports, for the generator on the path (the working tree's rocket_aero by default; PYTHONPATH= python ... for
another), how many it refused with an error, the largest step at Mach 1 (slope at 1 + 1e-9 over the slope at
1 - 1e-9, less 1) and the largest slope from Mach 1.0001 to 3 over slender-wing theory's at Mach 1, with the
planforms that give them. A fin's slope at Mach 1 is slender-wing theory's, pi s^2 / A_ref per fin, for any
planform (supersonic.fin_supersonic_slope's module text).
"""
from __future__ import annotations

import random
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if "--installed" not in sys.argv:
    sys.path[:0] = [str(ROOT / "ros2_ws/src" / p) for p in ("rocket_core", "rocket_aero")]

from rocket_aero.fins import fin_cna_single, section_shape  # noqa: E402
from rocket_core.geometry import FinPlanform  # noqa: E402


def main(n: int = 3000, seed: int = 5):
    rng = random.Random(seed)
    refused, jumps, peaks = [], [], []
    machs = np.linspace(1.0001, 3.0, 400)
    for _ in range(n):
        root = rng.uniform(0.5, 3)
        tip = rng.choice([0.0, rng.uniform(0.05, 1.2) * root])
        span = rng.uniform(0.2, 3)
        sweep = rng.uniform(-0.5, 2.5) * root
        section = rng.choice(["flat_plate", "wedge", "double_wedge", "airfoil"])
        fins = FinPlanform(4, root, tip, span, sweep, 0.0, 0.1, 0.02 * root)
        shape = section_shape(section, 0.02 * root, fins.mac)
        what = f"root {root:.2f} tip {tip:.2f} span {span:.2f} sweep {sweep:.2f} {section}"
        try:
            below = fin_cna_single(1.0 - 1e-9, fins, 1.0, shape)
            above = fin_cna_single(1.0 + 1e-9, fins, 1.0, shape)
            slopes = np.array([fin_cna_single(m, fins, 1.0, shape) for m in machs])
        except ValueError as err:
            refused.append(f"{what}: {err}")
            continue
        jumps.append((abs(above / below - 1.0), what))
        peaks.append((float(slopes.max() / below), float(machs[slopes.argmax()]), what))
    print(f"{n} planforms (seed {seed}): {len(refused)} refused with an error" + (f", e.g. {refused[0]}" if refused else ""))
    if jumps:
        j = max(jumps)
        p = max(peaks)
        print(f"largest step at Mach 1: {j[0]:.3g} ({j[1]})")
        print(f"largest slope above Mach 1 over slender-wing theory's: {p[0]:.3g} at Mach {p[1]:.4f} ({p[2]})")
        print(f"median of the largest slope over slender-wing theory's: {np.median([q[0] for q in peaks]):.3g}")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    main(*(int(a) for a in args))
