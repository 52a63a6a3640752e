"""Steps in the whole airframe's normal force against Mach number, for random airframes (issue 15: "any finned
rocket").

    python bench/airframe_mach_sweep.py [N] [SEED]     # default 30 airframes, seed 1

Draws N airframes (von Karman, tangent-ogive or conical nose of 2 to 6 calibres, cylinder 6 to 20, a boattail of
0.3 to 2 calibres to 0.5 to 0.95 of the diameter or none, four fins of any planform and section at or near the
base), evaluates C_N / alpha at alpha = 0.01 rad and the CP from Mach 1.0005 to 6 in steps of 0.01 with the
generator on the path (the working tree's rocket_aero by default) and lists every step between neighbouring Mach
numbers larger than 1 % in C_N,alpha or 0.05 calibre in the CP that stays a step when bisected down to 2^-14 of
the interval (a steep stretch, such as the fins' rise just past Mach 1, does not), with the switch it lies at where
it is one of the generator's designed ones (rocket_aero README, 'Limits'):

- 'cone b = 1': a conical nose reaching its Mach angle (beta tan(delta) = 1), where linear theory gave way to
  slender-body theory (its closed form falls to 1 there, slender-body theory has 2); since a conical nose carries
  the exact cone's normal force (rocket_aero.cone, 2026-12-24) no step is left there;
- 'boattail shadow': a boattail reaching it (Generator.boattail_shadowed: its term drops to 0).

Anything else is listed as 'other', with the airframe: a step that is not designed (before 2026-12-24 a tangent
ogive's tip, rocket_core.geometry).
"""
from __future__ import annotations

import math
import random
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if "--installed" not in sys.argv:
    sys.path[:0] = [str(ROOT / "ros2_ws/src" / p) for p in ("rocket_core", "rocket_aero")]

from rocket_aero import validation as v  # noqa: E402
from rocket_core.config_vehicle import BodyCfg, BoattailCfg, NoseCfg, RailButtonsCfg  # noqa: E402

D = 0.1                                   # body diameter [m]; the figures are in calibres and per radian
STEP_CN, STEP_CP = 0.01, 0.05             # what counts as a step between neighbouring Mach numbers


def draw(rng):
    nose_l = rng.uniform(2, 6) * D
    shape = rng.choice(["von_karman", "tangent_ogive", "conical"])
    body_l = rng.uniform(6, 20) * D
    bt = rng.choice([0.0, rng.uniform(0.3, 2) * D])
    aft = rng.uniform(0.5, 0.95) * D if bt else D
    root = rng.uniform(0.8, 2.5) * D
    tip = rng.uniform(0, 1) * root
    span = rng.uniform(0.5, 2) * D
    sweep = rng.uniform(0, 1.5) * root
    section = rng.choice(["flat_plate", "wedge", "double_wedge", "airfoil"])
    le = nose_l + body_l + bt - root - rng.uniform(0, 0.3) * D
    airframe = v.Airframe(nose=NoseCfg(length_m=nose_l, shape=shape, material="model"),
                          body=BodyCfg(diameter_m=D, length_m=body_l, wall_thickness_m=0.01, material="model"),
                          boattail=BoattailCfg(length_m=bt, aft_diameter_m=aft, material="model"),
                          fins=v._fins(4, root, tip, span, sweep, 0.03 * root, le, section),
                          rail_buttons=RailButtonsCfg(count=0))
    what = (f"{shape} nose {nose_l / D:.2f} cal, boattail {bt / D:.2f} cal to {aft / D:.2f}, fins root {root / D:.2f} "
            f"tip {tip / D:.2f} span {span / D:.2f} sweep {sweep / D:.2f} {section}")
    switches = []
    if shape == "conical":
        switches.append(("cone b = 1", math.sqrt(1.0 + (nose_l / (0.5 * D)) ** 2)))
    if bt > 0:
        switches.append(("boattail shadow", math.sqrt(1.0 + (bt / (0.5 * (D - aft))) ** 2)))
    return airframe, what, switches


def narrow(g, lo, hi, alpha, halvings=14):
    """(lo, hi, C_N,alpha ratio - 1, CP change [cal]) of a step inside [lo, hi] narrowed to 2^-halvings of it by
    bisection (the half with the larger change each time), None where the change shrinks with the interval below a
    tenth of the thresholds (a steep stretch, not a step)."""
    def at(m):
        cn, cp = g.normal(m, alpha)
        return cn, cp / D
    a, b = at(lo), at(hi)
    for _ in range(halvings):
        mid = 0.5 * (lo + hi)
        c = at(mid)
        left = max(abs(c[0] / a[0] - 1.0) / STEP_CN, abs(c[1] - a[1]) / STEP_CP)
        right = max(abs(b[0] / c[0] - 1.0) / STEP_CN, abs(b[1] - c[1]) / STEP_CP)
        if left >= right:
            hi, b = mid, c
        else:
            lo, a = mid, c
    rel, dcp = b[0] / a[0] - 1.0, b[1] - a[1]
    if abs(rel) < 0.1 * STEP_CN and abs(dcp) < 0.1 * STEP_CP:
        return None
    return lo, hi, rel, dcp


def main(n: int = 30, seed: int = 1):
    rng = random.Random(seed)
    machs = np.arange(1.0005, 6.0, 0.01)
    alpha = 0.01
    steps = []
    for _ in range(n):
        airframe, what, switches = draw(rng)
        g = v._generator(airframe)
        cn, cp = np.array([g.normal(m, alpha) for m in machs]).T
        cn, cp = cn / alpha, cp / D
        dcn, dcp = np.abs(np.diff(cn)) / cn[:-1], np.abs(np.diff(cp))
        for i in np.flatnonzero((dcn > STEP_CN) | (dcp > STEP_CP)):
            step = narrow(g, machs[i], machs[i + 1], alpha)
            if step is None:                               # steep but continuous (the fins' rise past Mach 1)
                continue
            lo, hi, rel, dcp_step = step
            at = next((name for name, m in switches if lo <= m <= hi), "other")
            steps.append((at, lo, hi, rel, dcp_step, what))
    print(f"{n} airframes (seed {seed}), Mach {machs[0]:.4f} to {machs[-1]:.4f} in steps of 0.01: {len(steps)} steps "
          f"over {STEP_CN:.0%} in C_N,alpha or {STEP_CP} calibre in the CP")
    for at, lo, hi, rel, dcp, what in sorted(steps, key=lambda s: -abs(s[3])):
        print(f"  {at:16s} Mach {lo:.4f} to {hi:.4f}: C_N,alpha {rel:+.1%}, CP {dcp:+.2f} cal  ({what})")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    main(*(int(a) for a in args[:2]))
