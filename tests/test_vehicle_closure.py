"""The Ad Astra II config closes the paper's open data (DESIGN.md 'Vehicle data the paper leaves open')."""
import pytest

from rocket_dynamics.mass import MassModel
from rocket_dynamics.motor import load_motor


def test_cg_travel_matches_paper_section_3_2(default_cfg):
    v = default_cfg.vehicle
    motor = load_motor(default_cfg.resolve(v.motor.eng_file), default_cfg.resolve(v.motor.rse_file))
    mm = MassModel(v, motor)
    full, dry = mm.at(0.0), mm.at(motor.burn_time_s + 1.0)
    # Section 3.2: the CG moves from 2.0965 m to 1.9288 m from the nose during the burn
    assert full.x_cg == pytest.approx(2.0965, abs=1e-3)
    assert dry.x_cg == pytest.approx(1.9288, abs=1e-3)
    # DESIGN.md closure: about 33.5 kg at lift-off and 22.3 kg after burnout
    assert full.mass == pytest.approx(33.5, abs=0.1)
    assert dry.mass == pytest.approx(22.3, abs=0.1)
    assert full.mass - dry.mass == pytest.approx(11.272, abs=1e-6)


def test_fin_reading_gives_stated_exposed_area(default_cfg):
    f = default_cfg.vehicle.fins
    # Table 4: exposed fin surface area 0.152 m^2, read as the total of the three fins
    assert f.count * 0.5 * (f.root_chord_m + f.tip_chord_m) * f.span_m == pytest.approx(0.152, rel=0.01)
