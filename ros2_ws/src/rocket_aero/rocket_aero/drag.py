"""Zero-lift drag correlations of the generator's build-up (physics-notes section 5.3): the stagnation
pressure, Fleeman's base drag, turbulent skin friction with roughness and compressibility, nose pressure drag
(a cone's by Hoerner, otherwise the von Karman nose's NASA TR-R-100 data scaled to the fineness), the fins'
edge pressure drag and Ackeret wave drag by cross-section, and C_A's growth with incidence. Functions of the
Mach number and the geometry only; Generator.drag_terms sums them for a vehicle."""
from __future__ import annotations

import math

import numpy as np

from rocket_core.jit import kernel

from .structure import hermite

# NASA TR-R-100 von Karman (Haack C=0) nose pressure drag at fineness 3 (physics-notes 5.3)
_VK_MACH = (0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.6, 2.0, 3.0)
_VK_CD = (0.0, 0.010, 0.027, 0.055, 0.070, 0.081, 0.095, 0.097, 0.091, 0.083)


def stagnation_cd(m: float) -> float:
    """0.85 q_stag / q (physics-notes 5.3)."""
    if m <= 1.0:
        r = 1.0 + m * m / 4.0 + m ** 4 / 40.0
    else:
        r = 1.84 - 0.76 / m ** 2 + 0.166 / m ** 4 + 0.035 / m ** 6
    return 0.85 * r


def base_cd(m: float) -> float:
    """Fleeman base drag coefficient on the base area."""
    return 0.12 + 0.13 * m * m if m < 1.0 else 0.25 / m


@kernel
def skin_friction(re: float, m: float, rel_rough: float) -> float:
    """Turbulent flat-plate C_f with roughness limit and compressibility (OpenRocket)."""
    if re < 1e4:
        cf = 1.48e-2
    else:
        cf = 1.0 / (1.50 * math.log(re) - 5.6) ** 2
    if rel_rough > 0:
        r_crit = 51.0 * rel_rough ** -1.039
        cf_rough = 0.032 * rel_rough ** 0.2
        if re > r_crit:
            cf = cf_rough
    else:
        cf_rough = 0.0
    if m < 1.0:
        return cf * (1.0 - 0.1 * m * m)
    turb = cf / (1.0 + 0.15 * m * m) ** 0.58
    rough = cf_rough / (1.0 + 0.18 * m * m) if rel_rough > 0 else 0.0
    return max(turb, rough)


def cone_pressure_cd(m, half_angle):
    """Pressure drag of a conical nose on its base area (Hoerner, Fluid-Dynamic Drag; OpenRocket technical
    documentation, appendix B): 0.8 sin^2 e up to Mach 0.8, sin e at Mach 1, 2.1 sin^2 e + 0.5 sin e / beta from
    Mach 1.3; cubics between (zero slope at 0.8; at 1 and 1.3 the slopes 4 / (gamma + 1) (1 - sin e / 2) and
    -1.1341 sin e). 10 deg cone: 8 to 14 % above exact conical flow (Taylor-Maccoll) from Mach 1.5 to 4 (tested)."""
    s = math.sin(half_angle)
    c08, c1 = 0.8 * s * s, s
    c13 = 2.1 * s * s + 0.5 * s / math.sqrt(1.3 ** 2 - 1.0)
    d1, d13 = 4.0 / 2.4 * (1.0 - 0.5 * s), -1.1341 * s
    if m <= 0.8:
        return c08
    if m >= 1.3:
        return 2.1 * s * s + 0.5 * s / math.sqrt(m * m - 1.0)
    a, b, ca, cb, da, db = (0.8, 1.0, c08, c1, 0.0, d1) if m < 1.0 else (1.0, 1.3, c1, c13, d1, d13)
    n, _ = hermite((m - a) / (b - a), b - a)        # the cubic Hermite basis of the beam elements
    return float(n @ (ca, da, cb, db))


def nose_pressure_cd(m, fineness, shape="von_karman"):
    """Nose pressure drag (on the base area): a cone's (cone_pressure_cd) for a conical nose; otherwise (an ogive,
    a profile) the von Karman nose's, TR-R-100 data scaled to the fineness."""
    if shape == "conical":
        return cone_pressure_cd(m, math.atan(0.5 / fineness))
    if m <= _VK_MACH[0]:
        return 0.0
    cd3 = float(np.interp(m, _VK_MACH, _VK_CD))
    if cd3 <= 0:
        return 0.0
    cs = stagnation_cd(m)
    return cs * (cd3 / cs) ** (math.log(fineness + 1.0) / math.log(4.0))


def fin_le_cd(m, le="rounded"):
    """Pressure drag of a flat plate's blunt leading edge (OpenRocket) on its frontal area."""
    if le == "square":
        return stagnation_cd(m)
    if m < 0.9:
        return (1.0 - m * m) ** -0.417 - 1.0
    if m < 1.0:
        return 1.0 - 1.785 * (m - 0.9)
    return 1.214 - 0.502 / m ** 2 + 0.1095 / m ** 4


# supersonic wave drag of each cross-section, c_d = K (t/c)^2 / beta on the planform area: Ackeret's linear theory,
# c_d = (2 / beta) * the chord mean of the squared surface slopes, both surfaces (Anderson, Modern Compressible
# Flow, sec. 4.15; Liepmann and Roshko 8.5). double wedge: slopes +-t/c, K = 4; biconvex (parabolic arc, the
# 'airfoil'): K = 16/3; wedge: slopes +-t/(2c) over the chord, K = 1; hexagonal with chamfers of f c at each
# edge: slopes +-t/(2 f c) over 2 f c, K = 2/f (4 at f = 1/2, the double wedge); flat plate: its faces have no
# slope, K = 0 (its blunt edges' drag is their pressure drag, fin_section_cd)
WAVE_K = {"double_wedge": 4.0, "airfoil": 16.0 / 3.0, "wedge": 1.0, "flat_plate": 0.0}


def fin_wave_k(section: str, chamfer: float | None = None) -> float:
    if section == "hexagonal":
        return 2.0 / chamfer
    return WAVE_K[section]


def fin_section_cd(m, section="flat_plate", leading_edge="rounded", trailing_edge=None, chamfer=None,
                   le_bluntness=0.0):
    """(leading edge, trailing edge) pressure drag on the fins' frontal area (thickness x span), and the wave
    drag factor K of c_d,wave = K (t/c)^2 / beta on their planform area, of a fin cross-section.

    flat_plate: the blunt edges' pressure drag (OpenRocket: a rounded leading edge, fin_le_cd; a trailing
    edge's base drag, half of it where rounded) and K = 0: linear theory gives the flat faces no wave drag, the
    blunt edges' own drag being their pressure drag (OpenRocket's build-up; until issue 15 the generator added
    4 (t/c)^2 / beta, the double wedge's, on top: 1.2 % of the Ad Astra II's apogee).
    airfoil, double_wedge, hexagonal: sharp closed edges (no edge pressure drag; the wave drag is the
    supersonic pressure drag of the whole section). wedge: a sharp leading edge and a blunt trailing edge of
    the full thickness (its base drag, base_cd).
    le_bluntness: a sharp section's blunted leading edge, its diameter 2 r over the thickness: a rounded edge's
    pressure drag (fin_le_cd) on its own frontal area 2 r x span (the flat plate's rounded edge is the case
    2 r = t). The faces' wave drag is kept whole (the rounded tip replaces a sharp one over about r of the
    chord)."""
    k = fin_wave_k(section, chamfer)
    if section == "flat_plate":
        te = trailing_edge or leading_edge
        return fin_le_cd(m, leading_edge), base_cd(m) * (0.5 if te == "rounded" else 1.0), k
    le = fin_le_cd(m, "rounded") * le_bluntness if le_bluntness > 0.0 else 0.0
    return le, (base_cd(m) if section == "wedge" else 0.0), k


def fin_wave_cd(m, k, tau):
    """K tau^2 / beta above Mach 1 on the planform area, ramped in over Mach 1 to 1.2 (beta held at its Mach 1.2
    value below: linear theory's 1/beta has no bound at Mach 1)."""
    if m <= 1.0:
        return 0.0
    beta = math.sqrt(max(m * m - 1.0, 1.2 ** 2 - 1.0))
    return min((m - 1.0) / 0.2, 1.0) * k * tau ** 2 / beta      # the order of the products as before: bit for bit


def axial_alpha_factor(alpha):
    """C_A(alpha)/C_A(0): 1 at 0, 1.3 at 17 deg with zero slope at both (cubic), physics-notes 5.3."""
    a = min(abs(alpha), math.radians(17.0)) / math.radians(17.0)
    return 1.0 + 0.3 * (3 * a * a - 2 * a ** 3)
