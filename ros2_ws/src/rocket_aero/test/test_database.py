"""The paper's lookup (eqs 24-28) on tables built from known functions, and Barrowman closed forms."""
import math

import numpy as np
import pytest

from rocket_aero.database import TABLES, AeroDatabase, AeroDatabaseError, CoefficientLookup


def make_db(fn3, fn2):
    mach = np.array([0.3, 0.8, 1.2, 2.6])
    inc = np.radians([0.0, 1.2, 2.4, 4.0])
    mass = np.array([22.0, 28.0, 33.5])
    t = {}
    for k, (axes, _, _) in TABLES.items():
        if axes == ("mach", "incidence"):
            t[k] = np.array([[fn2(m, a) for a in inc] for m in mach])
        elif axes == ("mass", "mach", "incidence"):
            t[k] = np.array([[[fn3(w, m, a) for a in inc] for m in mach] for w in mass])
        elif axes == ("mass", "mach"):
            t[k] = np.array([[w + m for m in mach] for w in mass])
        else:
            t[k] = np.array([2.0 * m for m in mach])
    return AeroDatabase.from_grid(0.0135, 0.131, mach, inc, mass, np.linspace(2.1, 1.9, 3), t)


def bilinear(m, a):
    return 0.3 + 0.5 * m + 7.0 * a + 2.0 * m * a


def trilinear(w, m, a):
    return 1.0 + 0.1 * w - 0.4 * m + 3.0 * a - 0.2 * w * a + 0.7 * m * a + 0.05 * w * m * a


def test_lookup_reproduces_bilinear_function_inside_the_grid():
    lk = CoefficientLookup(make_db(trilinear, bilinear))
    rng = np.random.default_rng(0)
    for _ in range(200):
        m, a, w = rng.uniform(0.3, 2.6), rng.uniform(0.0, math.radians(4.0)), rng.uniform(22.0, 33.5)
        assert lk.incidence_coefficient("cn", m, a).value == pytest.approx(bilinear(m, a), abs=1e-12)
        assert lk.incidence_coefficient("cm", m, a, w).value == pytest.approx(trilinear(w, m, a), abs=1e-12)


def test_eq28_linear_extrapolation_in_incidence_is_exact_for_linear_data():
    lk = CoefficientLookup(make_db(trilinear, bilinear))
    for a_deg in (5.0, 8.0, 15.0):
        a = math.radians(a_deg)
        r = lk.incidence_coefficient("cn", 1.0, a)
        assert r.value == pytest.approx(bilinear(1.0, a), abs=1e-12)
        assert r.slope == pytest.approx(7.0 + 2.0 * 1.0, abs=1e-12)
        assert not r.mach_clamped


def test_odd_and_even_coefficients_for_negative_incidence():
    lk = CoefficientLookup(make_db(trilinear, bilinear))
    a = math.radians(2.0)
    assert lk.incidence_coefficient("cn", 1.0, -a).value == pytest.approx(-bilinear(1.0, a))
    assert lk.incidence_coefficient("ca_off", 1.0, -a).value == pytest.approx(bilinear(1.0, a))
    assert lk.incidence_coefficient("ca_off", 1.0, -a).slope == pytest.approx(-(7.0 + 2.0))


def test_mach_beyond_the_table_clamps_and_says_so():
    lk = CoefficientLookup(make_db(trilinear, bilinear))
    r = lk.incidence_coefficient("cn", 3.5, math.radians(2.0))
    assert r.mach_clamped
    assert r.value == pytest.approx(bilinear(2.6, math.radians(2.0)), abs=1e-12)
    r = lk.incidence_coefficient("cn", 0.1, math.radians(2.0))
    assert r.mach_clamped and r.value == pytest.approx(bilinear(0.3, math.radians(2.0)), abs=1e-12)


def test_malformed_tables_are_refused_naming_coefficient_and_axis():
    db = make_db(trilinear, bilinear)
    grid = (db.s_ref, db.d_ref)
    mach = db.tables["cn"].axes["mach"]
    inc = db.tables["cn"].axes["incidence"]
    mass = db.tables["cm"].axes["mass"]
    raw = {k: t.data for k, t in db.tables.items()}
    bad = dict(raw)
    bad["cn"] = raw["cn"].copy()
    bad["cn"][1, 1] = float("nan")
    with pytest.raises(AeroDatabaseError, match="coefficient 'cn': data holds a non-finite value"):
        AeroDatabase.from_grid(*grid, mach, inc, mass, db.cg_by_mass[1], bad)
    with pytest.raises(AeroDatabaseError, match="coefficient 'ca_off': axis 'mach' must increase strictly"):
        AeroDatabase.from_grid(*grid, mach[::-1], inc, mass, db.cg_by_mass[1], raw)
    bad = dict(raw)
    bad["cm"] = raw["cm"][:, :2, :]
    with pytest.raises(AeroDatabaseError, match="coefficient 'cm': data has shape"):
        AeroDatabase.from_grid(*grid, mach, inc, mass, db.cg_by_mass[1], bad)
