"""The aerodynamic generator against published wind-tunnel and range data (docs/validation/, issue 15).

The bars are issue 15's: C_N,alpha within 15 % (25 % from Mach 0.9 to 1.3), the CP within 0.3 calibres,
the zero-yaw C_A within 20 %. Not every point meets them today: the misses are listed with their reason in
rocket_aero.validation.KNOWN_MISSES and the README's table. These tests fail when a point falls out of its
bar that is not listed, and when a listed miss no longer misses (the list and the table must then shrink).
"""
from __future__ import annotations

import math
from pathlib import Path

import pytest

from rocket_aero import validation as v

DATA = Path(__file__).resolve().parents[1] / "docs" / "validation"


@pytest.fixture(scope="module")
def points():
    return v.all_points(DATA)


def test_each_data_file_names_its_source_reference_and_geometry():
    for name in ("basic_finner.yaml", "arcas.yaml"):
        d = v.load(DATA, name)
        assert len(d["source"]) > 100 and "reading" in d, name
        assert {"area", "length"} <= set(d["reference"]), name
        assert "fins" in d["geometry"], name


def test_three_configurations_over_the_three_regimes(points):
    configs = {p.config for p in points}
    assert configs == {"basic_finner", "arcas_short", "arcas_long"}
    machs = [p.mach for p in points]
    assert min(machs) < 0.9 and any(0.9 <= m < 1.3 for m in machs) and max(machs) > 4.0
    assert sum(p.ca_data is not None for p in points) >= 8


def test_the_range_data_are_consistent_with_themselves():
    """DREV-TM-9703's CP from its own C_m,alpha / C_N,alpha lies on the fins' side of the 5.5-calibre CG and moves
    forward with Mach (the fins' lift falls as 1/beta, the nose's does not): a misread column would break it."""
    d = v.load(DATA, "basic_finner.yaml")
    cp = [5.5 - cma / cna for _, _, _, cna, cma in d["points"]]
    assert all(6.0 < c < 9.0 for c in cp)
    assert all(b < a + 0.05 for a, b in zip(cp, cp[1:]))


def test_every_point_meets_the_bars_or_is_a_listed_miss(points):
    unexplained = [(p.config, p.mach, q) for p in points for q in p.misses() if v.reason(p, q) == "?"]
    assert not unexplained, f"outside the bars with no listed reason: {unexplained}"


def test_every_listed_miss_still_misses(points):
    """A listed range with no miss left in it means the model improved: shrink KNOWN_MISSES and the table."""
    for cfg, lo, hi, q, key in v.KNOWN_MISSES:
        inside = [p for p in points if p.config == cfg and lo <= p.mach <= hi]
        assert inside, (cfg, lo, hi)
        assert any(q in p.misses() for p in inside), f"{cfg} Mach {lo}-{hi} {q} ({key}) meets its bar now"


def test_the_supersonic_points_from_mach_2_3_meet_the_bars_on_the_wind_tunnel_models(points):
    """Where linear theory holds (Mach 2.3 to 4.63, both Arcas models) every point is inside, most well inside."""
    far = [p for p in points if p.config.startswith("arcas") and p.mach >= 2.9]
    assert len(far) == 6
    assert all(abs(p.cn_alpha_error) < 0.08 and abs(p.cp_error_cal) < 0.3 for p in far)


def test_the_basic_finner_cp_is_within_the_bar_at_every_mach_number(points):
    bf = [p for p in points if p.config == "basic_finner"]
    assert len(bf) == 8
    assert max(abs(p.cp_error_cal) for p in bf) < 0.3
    # the comparison is at the flights' RMS yaw: the twin's secant slope there is above its slope at 0
    p = bf[-1]
    gen = v._generator(v.basic_finner(v.load(DATA, "basic_finner.yaml")))
    assert p.cn_alpha_twin > gen.normal(p.mach, math.radians(0.01))[0] / math.radians(0.01)


def test_the_body_alone_follows_the_fins_off_measurements_from_mach_1_8():
    """The Arcas models with the fins off: from Mach 1.8 up the twin's body (linear theory along nose, cylinder and
    15 deg boattail) is within 0.25 /rad of the measured slope (of 2.6 to 4.6); this is what locates the misses in
    the fins' increment (the table's diagnostic), not in the body."""
    rows = v.fin_increments(v.load(DATA, "arcas.yaml"))
    far = [r for r in rows if r[1] >= 1.8]
    assert len(far) == 10
    assert max(abs(twin - data) for _, _, data, twin, _, _ in far) < 0.25


def test_the_basic_finners_axial_force_leaves_its_bases_a_possible_pressure():
    """What the range's zero-yaw C_X leaves for the blunt bases (the body's base and the fins' trailing edges)
    after the twin's friction, nose, wave and leading-edge drag is a base pressure between vacuum and the free
    stream at every Mach number (a base cannot fall below vacuum: C_p >= -2 / (gamma M^2)). Without the fins'
    blunted leading edges (radius 0.004 calibre, DREV-TM-9703 Table I; modelled sharp until 2026-12-23) it is
    past vacuum from Mach 3.7: that term, not the base, was the axial force's missing part."""
    data = v.load(DATA, "basic_finner.yaml")
    budget = v.base_budget(data)
    gen = v._generator(v.basic_finner(data))
    o, f = gen.out, gen.fins
    base_area = (math.pi * o.aft_radius ** 2 + f.count * f.thickness * f.span) / gen.a_ref
    assert len(budget) == 8
    for m, implied, vacuum, twin in budget:
        assert vacuum < implied < 0.0, m
        le = gen.drag_terms(m, False)["fin_le"]
        assert le > 0.0
        without_le = implied - le / base_area
        if m > 3.5:
            assert without_le < vacuum, m
