"""Linearised supersonic body theory against its closed forms and limits."""
import math

import numpy as np
import pytest

from rocket_aero.supersonic import body_normal_force_distribution
from rocket_core.geometry import nose_radius


def _cn(x, dcn):
    return float(np.trapezoid(dcn, x))


@pytest.mark.parametrize("mach,half_angle_deg", [(1.5, 5.0), (2.0, 10.0), (2.6, 12.0)])
def test_cone_reproduces_the_conical_closed_form(mach, half_angle_deg):
    # conical flow: g = k xi, Phi_r = -beta^2 k int_0^T cosh^2, Phi_x = beta k sinh T, cosh T = 1/b,
    # so C_N,alpha = 2 sqrt(1 - b^2) / (sqrt(1 - b^2) + b^2 acosh(1/b)), b = beta tan(delta)
    delta = math.radians(half_angle_deg)
    x = np.linspace(0.0, 1.0, 4001)
    r = x * math.tan(delta)
    xs, dcn = body_normal_force_distribution(x, r, mach, math.pi * r[-1] ** 2, n_nodes=200)
    b = math.sqrt(mach ** 2 - 1) * math.tan(delta)
    s = math.sqrt(1 - b * b)
    assert _cn(xs, dcn) == pytest.approx(2 * s / (s + b * b * math.acosh(1 / b)), rel=1e-5)
    # conical: the load grows linearly, so the CP sits at 2/3 of the length
    assert float(np.trapezoid(dcn * xs, xs)) / _cn(xs, dcn) == pytest.approx(2 / 3, rel=1e-3)


def test_tends_to_slender_body_theory_near_mach_one():
    # slender-body theory: nose 2, cylinder 0, boattail 2 (A_aft - A) / A
    R, ln, lc, lb, r_aft = 0.0655, 0.695, 2.115, 0.131, 0.052
    x = np.linspace(0.0, ln + lc + lb, 8001)
    r = np.where(x < ln, nose_radius("von_karman", x, ln, R), R)
    r = np.where(x > ln + lc, R + (r_aft - R) * (x - ln - lc) / lb, r)
    xs, dcn = body_normal_force_distribution(x, r, 1.0005, math.pi * R * R, n_nodes=1600)
    nose = xs <= ln
    tail = xs >= ln + lc
    assert _cn(xs[nose], dcn[nose]) == pytest.approx(2.0, rel=5e-3)
    assert _cn(xs[tail], dcn[tail]) == pytest.approx(2 * ((r_aft / R) ** 2 - 1), rel=1e-2)
    cyl = (xs > ln) & (xs < ln + lc)
    assert abs(_cn(xs[cyl], dcn[cyl])) < 2e-3


def test_supersonic_lift_carries_over_onto_the_cylinder():
    # above Mach 1 part of the nose's lift reaches the first two calibres of cylinder behind it
    # (zero in slender-body theory), and that share grows with Mach
    R, ln = 0.5, 2.5
    x = np.linspace(0.0, ln + 2.0, 8001)
    r = np.where(x < ln, nose_radius("von_karman", x, ln, R), R)
    share = []
    for mach in (1.5, 2.0, 2.6):
        xs, dcn = body_normal_force_distribution(x, r, mach, math.pi * R * R)
        cyl = xs >= ln
        share.append(_cn(xs[cyl], dcn[cyl]))
    assert share[0] > 0.0 and share[0] < share[1] < share[2]


def test_refuses_a_body_steeper_than_its_mach_cone():
    x = np.linspace(0.0, 1.0, 1001)
    with pytest.raises(ValueError, match="Mach"):
        body_normal_force_distribution(x, np.where(x < 0.5, x * 0.1, 0.05 + (x - 0.5) * 0.8), 2.0, 0.01)
    with pytest.raises(ValueError, match="Mach > 1"):
        body_normal_force_distribution(x, x * 0.1, 0.9, 0.01)
