"""One fin's aerodynamics in isolation, on the reference area: its normal-force slope across Mach (Diederich up to
Mach 1; linear thin-wing theory bounded by slender-wing theory above, rocket_aero.supersonic), what its
cross-section does to that slope (section_shape), and its CP along the mean aerodynamic chord (fin_cp_fraction).
The generator (rocket_aero.generator) puts the fins on the body: their count, interference and local stream."""
from __future__ import annotations

import math
from functools import lru_cache
from typing import NamedTuple

import numpy as np

from rocket_core.geometry import FinPlanform

from .supersonic import fin_supersonic_slope, section_lift_factor


def _fin_cna_sub(m, fins: FinPlanform, a_ref):
    beta = math.sqrt(max(1.0 - m * m, 1e-6))
    s2 = fins.span ** 2
    gc = math.cos(fins.midchord_sweep)
    return 2.0 * math.pi * (s2 / a_ref) / (1.0 + math.sqrt(1.0 + (beta * s2 / (fins.area * gc)) ** 2))


class SectionShape(NamedTuple):
    """What the fins' lift slope takes from the cross-section (section_shape)."""
    rise: float = 0.0        # the thickness gained from leading to trailing edge, over the chord (wedge: t/c)
    le_slope: float = 0.0    # the leading-edge faces' slope dy/dx, streamwise (flat plate: 0)


FLAT = SectionShape()


def section_shape(section: str, thickness: float, mac: float, chamfer: float | None = None) -> SectionShape:
    """A section's rise and leading-edge face slope at t/c = thickness / mean aerodynamic chord, drawn as for
    the wave drag: double wedge t/c, wedge t/(2c), hexagonal t/(2 f c), biconvex 2 t/c at the leading edge;
    a wedge rises by its full thickness, the closed sections and the flat plate by none."""
    tau = thickness / mac
    le = {"double_wedge": tau, "wedge": 0.5 * tau, "airfoil": 2.0 * tau, "flat_plate": 0.0,
          "hexagonal": 0.5 * tau / chamfer if chamfer else 0.0}[section]
    return SectionShape(tau if section == "wedge" else 0.0, le)


def _fin_cna_sup(m, fins: FinPlanform, a_ref, shape=FLAT):
    """Linear thin-wing theory per fin, both surfaces, bridged across the leading edge's transonic band, times
    the section's second-order factor (rocket_aero.supersonic)."""
    slope = fin_supersonic_slope(m, fins.span, fins.root_chord, fins.tip_chord, fins.sweep_length,
                                 shape.le_slope)
    if shape.rise > 0.0:
        slope *= section_lift_factor(m, fins.le_sweep, shape.rise)
    return (fins.area / a_ref) * slope


def fin_cna_single(m, fins: FinPlanform, a_ref, shape=FLAT):
    """Normal-force slope of one fin [1/rad on A_ref] across Mach: Diederich up to Mach 1, linear theory
    bounded by slender-wing theory above (rocket_aero.supersonic.fin_supersonic_slope), with the section's
    effects (``shape``: section_shape); both give slender-wing theory, pi s^2 / A_ref per fin, at Mach 1."""
    if m <= 1.0:
        return _fin_cna_sub(m, fins, a_ref)
    return _fin_cna_sup(m, fins, a_ref, shape)


def _rectangle_cp(ar, m):
    """Linear theory's CP of a rectangular wing over its chord, (A beta - 0.67) / (2 A beta - 1) (the exact
    (1/2)(1 - 2/(3 beta A)) / (1 - 1/(2 beta A)) with 2/3 rounded). Valid while the tip Mach cones do not
    overlap, beta A >= 1 (there 0.33 of the chord); singular at beta A = 1/2."""
    b = math.sqrt(m * m - 1.0)
    return (ar * b - 0.67) / (2.0 * ar * b - 1.0)


@lru_cache(maxsize=256)
def _low_aspect_ratio_cp(ar):
    """(M_end, quintic coefficients) of fin_cp_fraction's bridge for A < 1/sqrt(3): the paper's conditions moved to
    where linear theory's CP starts to hold, beta A = 1."""
    m_end = math.sqrt(1.0 + 1.0 / (ar * ar))                 # beta A = 1
    y = _rectangle_cp(ar, m_end)
    d = 0.34 * ar * ar * m_end                               # d/dM: 0.34 / (2 A beta - 1)^2 A M / beta at A beta = 1
    powers = np.arange(6)
    rows = [0.5 ** powers, powers * 0.5 ** np.maximum(powers - 1, 0),
            m_end ** powers, powers * m_end ** np.maximum(powers - 1, 0),
            powers * (powers - 1) * m_end ** np.maximum(powers - 2, 0),
            powers * (powers - 1) * (powers - 2) * m_end ** np.maximum(powers - 3, 0)]
    return m_end, tuple(np.linalg.solve(np.array(rows), [0.25, 0.0, y, d, 0.0, 0.0]))


def fin_cp_fraction(m, fins: FinPlanform):
    """X_f / MAC (physics-notes 5.1): 0.25 up to Mach 0.5; from Mach 2 the rectangular wing's linear-theory CP
    (_rectangle_cp); between, the quintic with value and slope matched at both ends and no curvature at Mach 2
    (the paper's coefficients, OpenRocket's FinSetCalc). That needs beta A >= 1 at Mach 2, A >= 1/sqrt(3) = 0.577
    (A = 2 s^2 / S_fin; the Ad Astra II's 1.5, the Arcas' 1.52): below, the formula's Mach 2 value is past its
    validity and the paper's polynomial singular at A = 0.2887 (-43 MACs at A = 0.3). For such low aspect ratio
    fins (long chords on a short span) the same quintic runs to where beta A = 1 instead, the formula from there:
    the bridge within 0.19 to 0.33 of the MAC (0.5 far above), continuous in Mach and at A = 1/sqrt(3)."""
    ar = 2.0 * fins.span ** 2 / fins.area
    if m <= 0.5:
        return 0.25
    if ar * math.sqrt(3.0) < 1.0:
        m_end, p = _low_aspect_ratio_cp(ar)
        return _rectangle_cp(ar, m) if m >= m_end else sum(c * m ** i for i, c in enumerate(p))
    if m >= 2.0:
        return _rectangle_cp(ar, m)
    den = (1.0 - 3.4641 * ar) ** 2
    p = [9.16049 * (ar - 0.588838) * (ar - 0.20624) / den,
         -31.6049 * (ar - 0.705375) * (ar - 0.198476) / den,
         55.3086 * (ar - 0.711482) * (ar - 0.196772) / den,
         -39.5062 * (ar - 0.72074) * (ar - 0.194245) / den,
         12.8395 * (ar - 0.725688) * (ar - 0.19292) / den,
         -1.58025 * (ar - 0.728769) * (ar - 0.192105) / den]
    return sum(c * m ** i for i, c in enumerate(p))
