"""The exact cone at small incidence (rocket_aero.cone) against slender-body theory and NACA TN 3527's values."""
import math

import pytest

from rocket_aero.cone import exact_cone_normal_force_slope
from rocket_aero.supersonic import cone_normal_force_slope

# NACA TN 3527 (Syvertson and Dennis 1956) Tables I and II, cones without afterbody: the second-order shock-
# expansion column, which for a cone is the exact cone's value, at Mach 3.00, 4.24, 5.05 and 6.28
TN3527 = {7: (1.91, 1.89, 1.88, 1.88), 5: (1.88, 1.87, 1.87, 1.88), 3: (1.83, 1.85, 1.86, 1.88)}
MACHS = (3.00, 4.24, 5.05, 6.28)


@pytest.mark.parametrize("fineness", sorted(TN3527))
def test_the_exact_cones_normal_force_slope_is_the_reports(fineness):
    """Taylor-Maccoll's flow and Stone's first-order perturbation of it, the shock's displacement fixed by tangency:
    the cone's C_N,alpha to the report's two decimals (within 0.006) at every Mach number, where linear theory's
    closed form is 4.5 to 40 % lower."""
    delta = math.atan(0.5 / fineness)
    for m, ref in zip(MACHS, TN3527[fineness]):
        exact = exact_cone_normal_force_slope(m, delta)
        assert exact == pytest.approx(ref, abs=0.006), (fineness, m)
        b = math.sqrt(m * m - 1.0) * math.tan(delta)
        if b < 1.0:
            assert cone_normal_force_slope(m, delta) < 0.96 * exact, (fineness, m)


def test_a_slender_cone_has_slender_body_theorys_slope_and_a_detached_shock_is_refused():
    # slender-body theory: 2 (A_base / A_ref) for any Mach number, delta -> 0
    for m in (1.5, 3.0):
        assert exact_cone_normal_force_slope(m, math.radians(0.5)) == pytest.approx(2.0, abs=0.005)
    # a 30 deg cone detaches its shock below about Mach 1.4 (NACA Report 1135, chart 5)
    with pytest.raises(ValueError, match="detached"):
        exact_cone_normal_force_slope(1.2, math.radians(30.0))
    exact_cone_normal_force_slope(2.0, math.radians(30.0))                   # attached at Mach 2


def test_the_tabulated_cone_is_the_direct_solution_and_meets_slender_body_theory_at_mach_one():
    """rocket_aero.cone_data (python tools/cone_table.py) interpolated (ConeSlope) off its grid of half-angles and Mach
    numbers is the direct solution within 1e-3 (measured 2.4e-4); the hypersonic end tends to Newtonian theory's
    2 cos^2(delta) (within 2 % at Mach 12 from 13 deg); below the Mach number at which the flow along the cone turns
    supersonic, the cubic bridge meets slender-body theory's 2 at Mach 1 and the exact value there, continuously."""
    from rocket_aero.cone import ConeSlope
    for deg in (2.5, 13.3, 26.7):
        delta = math.radians(deg)
        c = ConeSlope(delta)
        for m in (c.bottom * 1.03, 2.7, 7.3):
            assert c(m) == pytest.approx(exact_cone_normal_force_slope(m, delta), abs=1e-3), (deg, m)
        if deg > 10:
            assert c(12.0) == pytest.approx(2.0 * math.cos(delta) ** 2, rel=0.02), deg
        assert c(1.0) == 2.0 and c(1.0 + 1e-9) == pytest.approx(2.0, abs=1e-6)
        e = 1e-7
        assert c(c.bottom - e) == pytest.approx(c(c.bottom + e), abs=1e-5), deg
