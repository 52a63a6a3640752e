"""Boundary-layer profiles, soundings (and their refusal), gust timing in the environment model."""
import math

import pytest

from rocket_core.config import WindCfg
from rocket_core.sounding import SoundingError, read_sounding
from rocket_env.wind import WindModel

SOUNDING = """# a test sounding (Wyoming TEXT:LIST column names)
   PRES   HGHT   TEMP   DRCT   SKNT
    hPa      m      C    deg   knot
-----------------------------------
  990.0    220   15.0    270     10
  900.0   1030    9.0    280     20
  700.0   3010   -3.0    300     40
"""


def test_power_law_and_log_law_profiles():
    w = WindModel(WindCfg(model="power_law", speed_mps=5.0, from_direction_deg=90.0, reference_height_m=10.0,
                          power_law_exponent=1 / 7))
    assert w.speed_at(10.0) == pytest.approx(5.0)
    assert w.speed_at(80.0) == pytest.approx(5.0 * 8 ** (1 / 7))
    n, e, d = w.at(80.0)                       # from the east: air moves west
    assert (n, d) == pytest.approx((0.0, 0.0), abs=1e-12) and e == pytest.approx(-5.0 * 8 ** (1 / 7))
    lg = WindModel(WindCfg(model="logarithmic", speed_mps=5.0, reference_height_m=10.0, roughness_length_m=0.03))
    assert lg.speed_at(100.0) == pytest.approx(5.0 * math.log(100 / 0.03) / math.log(10 / 0.03))
    assert lg.speed_at(0.02) == 0.0


def test_sounding_is_read_converted_and_used(tmp_path):
    p = tmp_path / "s.txt"
    p.write_text(SOUNDING)
    s = read_sounding(p, site_altitude_m=220.0)
    assert s.height_m == (0.0, 810.0, 2790.0)
    assert s.speed_mps[1] == pytest.approx(20 * 0.514444)
    t, pr = s.atmosphere(405.0)                # halfway: T linear, log p linear
    assert t == pytest.approx(273.15 + 12.0)
    assert pr == pytest.approx(math.sqrt(99000.0 * 90000.0))
    w = WindModel(WindCfg(model="sounding"), s)
    n, e, _ = w.at(0.0)
    assert (n, e) == pytest.approx((0.0, 10 * 0.514444), abs=1e-9)   # from 270 deg: blows east


@pytest.mark.parametrize("bad,expect", [
    ("  900.0   1030    9.0    280\n", ":8: expected 5 fields"),
    ("  900.0   1030    9.0    abc     20\n", ":8: field DRCT = 'abc' is not a number"),
    ("  900.0    100    9.0    280     20\n", ":8: field HGHT = 100 m does not increase"),
    ("  900.0   4030  -300.0   280     20\n", ":8: field TEMP = -300 is impossible"),
])
def test_bad_sounding_lines_are_refused_naming_line_and_field(tmp_path, bad, expect):
    p = tmp_path / "s.txt"
    p.write_text(SOUNDING + bad)
    with pytest.raises(SoundingError, match=expect.replace("(", r"\(").replace(")", r"\)")):
        read_sounding(p)


def test_sounding_header_must_name_height_and_wind(tmp_path):
    p = tmp_path / "s.txt"
    p.write_text("PRES HGHT TEMP\n990 220 15\n900 1030 9\n")
    with pytest.raises(SoundingError, match="header must name HGHT, DRCT and SKNT or SPED"):
        read_sounding(p)
