"""Parachute inflation (eqs 29-31) and deployment triggers."""
import math

import pytest

from rocket_core.loadmodel import ParachuteLoad, parachute_force
from rocket_recovery.parachute import Canopy


def dgb(beta=1.0):
    # Section 3.4: disk-gap-band, C_D0 = 0.55, beta = 1
    return Canopy("drogue", 0.55 * math.pi * 0.9 ** 2 / 4, 0.9, beta, 8.0, "apogee", 0.0, 0.0)


def test_filling_time_and_linear_inflation_of_a_slotted_canopy():
    c = dgb()
    v0 = 40.0
    tf = 8.0 * 0.9 / v0                     # eq. 31
    for frac in (0.0, 0.25, 0.5, 1.0):
        a, rate = c.drag_area(10.0, v0, 10.0 + frac * tf)
        assert a == pytest.approx(c.cds0 * frac)          # eq. 30 with beta = 1
    a, rate = c.drag_area(10.0, v0, 10.0 + 2 * tf)
    assert a == pytest.approx(c.cds0) and rate == 0.0
    assert c.drag_area(10.0, v0, 9.9) == (0.0, 0.0)


def test_solid_canopy_inflation_exponent_six():
    c = dgb(beta=6.0)
    tf = 8.0 * 0.9 / 40.0
    a, _ = c.drag_area(0.0, 40.0, 0.5 * tf)
    assert a == pytest.approx(c.cds0 * 0.5 ** 6)


def test_drag_opposes_the_relative_wind_with_eq29_magnitude():
    p = ParachuteLoad(0.0, 0.35, 0.0, 0.35)
    v = (3.0, -4.0, 12.0)
    f = parachute_force(p, 0.0, v, 1.1)
    speed = 13.0
    assert math.sqrt(sum(c * c for c in f)) == pytest.approx(0.5 * 1.1 * speed ** 2 * 0.35)
    assert sum(a * b for a, b in zip(f, v)) == pytest.approx(-0.5 * 1.1 * speed ** 3 * 0.35)
