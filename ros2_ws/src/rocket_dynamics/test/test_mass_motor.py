"""Motor file and mass model against published and analytic values."""
import math
from pathlib import Path

import numpy as np
import pytest

from rocket_dynamics.mass import shell_of_revolution
from rocket_dynamics.motor import MotorFileError, load_motor, read_eng

MOTORS = Path(__file__).resolve().parents[2] / "rocket_bringup" / "config" / "motors"


def test_o3400_file_matches_published_header():
    m = load_motor(MOTORS / "Cesaroni_O3400-IM.eng", MOTORS / "Cesaroni_O3400-IM.rse")
    # ThrustCurve.org / RASP header: 21041 N s total impulse, 6.322 s burn, 11.272 of 16.842 kg propellant
    assert abs(m.total_impulse() - 21041.0) < 0.005 * 21041.0
    assert m.burn_time_s == pytest.approx(6.322)
    assert m.hardware_mass_kg == pytest.approx(5.570, abs=1e-9)
    # the .rse column, not the paper's Table 10 (one row late from 3.658 s): 2.483 kg at 3.658 s
    assert m.propellant(3.658) == pytest.approx(2.48287, abs=1e-5)
    assert m.thrust(2.176) == pytest.approx(4698.582, abs=1e-3)
    assert m.thrust(-0.1) == 0.0 and m.thrust(7.0) == 0.0


def test_malformed_eng_file_is_refused_with_line(tmp_path):
    p = tmp_path / "bad.eng"
    p.write_text("; c\nO3400 98 1239 P 11.272 16.842 CTI\n0.1 100\n0.05 200\n")
    with pytest.raises(MotorFileError, match=r"bad.eng:4: time 0.05 does not increase"):
        read_eng(p)


def test_thin_cylinder_shell_inertia_is_analytic():
    r, L, t, rho = 0.0655, 2.0, 0.002, 2000.0
    x = np.linspace(0.0, L, 2001)
    p = shell_of_revolution("tube", x, np.full_like(x, r), t, rho)
    m = 2 * math.pi * r * L * t * rho
    assert p.mass == pytest.approx(m, rel=1e-9)
    assert p.ixx == pytest.approx(m * r * r, rel=1e-9)
    assert p.iyy == pytest.approx(m * (r * r / 2 + L * L / 12), rel=1e-6)
