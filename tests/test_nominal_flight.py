"""Nominal flight (85 deg, no wind, US76) in process, against the paper's Section 3.7."""
import math

import pytest

from rocket_core.results import format_summary, summarize

PAPER_MAX_SPEED = 566.0      # m/s, Section 3.7
PAPER_MAX_MACH = 1.66


@pytest.fixture(scope="module")
def nominal(nominal_inprocess):
    return nominal_inprocess


def test_max_speed_within_5_percent_of_the_paper(nominal):
    s = summarize(nominal)
    print("\n" + format_summary(s, "nominal flight, in-process lockstep"))
    print(f"paper: max speed {PAPER_MAX_SPEED} m/s, Mach {PAPER_MAX_MACH}")
    assert s.max_speed_mps == pytest.approx(PAPER_MAX_SPEED, rel=0.05)


def test_flight_sequence_is_complete_and_ordered(nominal):
    names = [e.name for e in nominal.events]
    for n in ("ignition", "rail_exit", "burnout", "apogee", "drogue_deploy", "main_deploy", "touchdown"):
        assert n in names
    t = {e.name: e.t for e in nominal.events}
    assert t["rail_exit"] < t["burnout"] < t["apogee"] < t["drogue_deploy"] < t["main_deploy"] < t["touchdown"]
    # the drogue opens one configured delay after apogee detection
    assert t["drogue_deploy"] - t["apogee"] == pytest.approx(1.0, abs=0.011)


def test_descent_rates_follow_the_canopy_sizing(nominal, default_cfg):
    """Steady descent under the drogue and main: m g = 1/2 rho V^2 (C_D S), eq. 32 inverted."""
    import numpy as np
    from rocket_env.atmosphere import us76
    r = nominal
    t = {e.name: e.t for e in r.events}
    dry = r.mass_kg[-1]
    g = 9.79
    rc = default_cfg.recovery
    s_d = rc.drogue.cd0 * math.pi * rc.drogue.diameter_m ** 2 / 4
    s_m = rc.main.cd0 * math.pi * rc.main.diameter_m ** 2 / 4
    for t_check, cds in ((t["main_deploy"] - 20.0, s_d), (t["touchdown"] - 2.0, s_d + s_m)):
        i = int(np.searchsorted(r.t, t_check))
        rho = us76(r.height_agl_m[i] + default_cfg.launch.altitude_m).density
        v_terminal = math.sqrt(2 * dry * g / (rho * cds))
        assert r.speed_mps[i] == pytest.approx(v_terminal, rel=0.03)


def test_static_margin_positive_over_the_powered_flight(nominal, default_cfg):
    from rocket_aero.plots import cp_and_margin
    from rocket_bringup.inprocess import Models
    db = Models(default_cfg).aero.db
    burn = nominal.thrust_n > 0
    margins = [cp_and_margin(db, m, w)[1] for m, w in zip(nominal.mach[burn], nominal.mass_kg[burn])]
    assert len(margins) > 600 and min(margins) > 1.0     # calibres; > 0 is the stability condition
