"""US76 against the official Table I rows (physics-notes 3.2) and the wind conventions."""
import math

import numpy as np
import pytest

from rocket_env.atmosphere import us76
from rocket_env.wind import from_direction_to_ned

# z [m], T [K], p [Pa], rho [kg/m^3] from NOAA-S/T 76-1562 Table I (physics-notes 3.2)
TABLE_I = [
    (0, 288.150, 1.01325e5, 1.2250), (1000, 281.651, 8.9876e4, 1.1117), (2000, 275.154, 7.9501e4, 1.0066),
    (5000, 255.676, 5.4048e4, 7.3643e-1), (10000, 223.252, 2.6499e4, 4.1351e-1),
    (11000, 216.774, 2.2699e4, 3.6480e-1), (15000, 216.650, 1.2111e4, 1.9476e-1),
    (20000, 216.650, 5.5293e3, 8.8910e-2), (25000, 221.552, 2.5492e3, 4.0084e-2),
    (30000, 226.509, 1.1970e3, 1.8410e-2), (32000, 228.490, 8.8906e2, 1.3555e-2),
    (36000, 239.282, 4.9852e2, 7.2579e-3), (40000, 250.350, 2.8714e2, 3.9957e-3),
    (45000, 264.164, 1.4910e2, 1.9663e-3), (47400, 270.650, 1.1022e2, 1.4187e-3),
    (50000, 270.650, 7.9779e1, 1.0269e-3), (55000, 260.771, 4.2525e1, 5.6810e-4),
    (60000, 247.021, 2.1958e1, 3.0968e-4), (65000, 233.292, 1.0929e1, 1.6321e-4),
    (70000, 219.585, 5.2209, 8.2829e-5), (75000, 208.399, 2.3881, 3.9921e-5),
    (80000, 198.639, 1.0524, 1.8458e-5), (85000, 188.893, 4.4568e-1, 8.2196e-6),
]


@pytest.mark.parametrize("z,t,p,rho", TABLE_I)
def test_us76_reproduces_table_i(z, t, p, rho):
    a = us76(float(z))
    assert abs(a.temperature - t) < 0.01
    # the table prints 5 significant figures: 1e-4 relative (physics-notes 3.2 note on 15 km)
    assert a.pressure == pytest.approx(p, rel=1e-4)
    assert a.density == pytest.approx(rho, rel=1e-4)


def test_us76_sea_level_sound_speed_and_viscosity():
    a = us76(0.0)
    assert a.speed_of_sound == pytest.approx(340.29, abs=0.01)
    assert a.viscosity == pytest.approx(1.7894e-5, rel=1e-4)   # US76 Table III


def test_us76_refuses_below_minus_5_km_and_never_returns_nan():
    with pytest.raises(ValueError, match="below the model's lower limit"):
        us76(-5001.0)
    for z in (86000.0, 86001.0, 120000.0, 500000.0, 1.0e6, 1.5e6):
        a = us76(z)
        assert all(math.isfinite(v) and v > 0 for v in (a.temperature, a.pressure, a.density, a.speed_of_sound))


# US76 Table I above 86 km (physics-notes 3.4): z [km], T [K], p [Pa], rho [kg/m^3]
TABLE_UPPER = [(100, 195.08, 3.2011e-2, 5.604e-7), (150, 634.39, 4.5422e-4, 2.076e-9),
               (200, 854.56, 8.4736e-5, 2.541e-10), (300, 976.01, 8.7704e-6, 1.916e-11),
               (500, 999.24, 3.0236e-7, 5.215e-13), (1000, 1000.00, 7.5138e-9, 3.561e-15)]


@pytest.mark.parametrize("zk,t,p,rho", TABLE_UPPER)
def test_us76_upper_atmosphere_within_2_percent_of_table_i(zk, t, p, rho):
    a = us76(zk * 1000.0)
    assert a.temperature == pytest.approx(t, rel=0.02)
    assert a.pressure == pytest.approx(p, rel=0.02)
    assert a.density == pytest.approx(rho, rel=0.02)


def test_us76_is_continuous_at_86_km():
    lo, hi = us76(85999.9), us76(86000.1)
    assert hi.pressure == pytest.approx(lo.pressure, rel=1e-4)
    assert hi.density == pytest.approx(lo.density, rel=1e-3)
    assert abs(hi.temperature - lo.temperature) < 0.1     # molecular-scale (below) vs kinetic (above)


def test_us76_array_equals_the_scalar_model():
    from rocket_env.atmosphere import us76_array
    z = np.concatenate([np.linspace(-5000.0, 86000.0, 301), np.linspace(86500.0, 1.2e6, 101)])
    arr = us76_array(z)
    for k, zz in enumerate(z):
        a = us76(float(zz))
        for name in ("temperature", "pressure", "density", "speed_of_sound", "viscosity"):
            assert arr[name][k] == pytest.approx(getattr(a, name), rel=2e-6), (name, zz)


def test_wind_from_north_blows_south():
    n, e, d = from_direction_to_ned(10.0, 0.0)
    assert (n, e, d) == pytest.approx((-10.0, 0.0, 0.0))
    n, e, d = from_direction_to_ned(5.0, 270.0)      # from the west: air moves east
    assert (n, e) == pytest.approx((0.0, 5.0), abs=1e-12)


def test_mil_hdbk_310_reproduces_the_mathworks_example():
    # atmosnonstd(1000,'Profile','High density','1%',5): T 248.1455 K, rho 1.2620, p 8.9893e4 Pa, a 315.79 m/s
    from rocket_env.mil_hdbk_310 import MilHdbk310, geopotential_to_geometric
    a = MilHdbk310("high_density", 1, 5).at(geopotential_to_geometric(1000.0))
    assert a.temperature == pytest.approx(248.1455, abs=5e-5)
    assert a.density == pytest.approx(1.2620, abs=5e-5)
    assert a.pressure == pytest.approx(8.9893e4, abs=5.0)
    assert a.speed_of_sound == pytest.approx(315.79, abs=0.005)


def test_mil_hdbk_310_table_rows_and_log_density_between_them():
    from rocket_env.mil_hdbk_310 import MilHdbk310
    hot = MilHdbk310("high_temperature", 1, 10)
    assert hot.at(10000.0).temperature == pytest.approx(245.985)       # HT10 row at 10 km (physics-notes 4.2)
    assert hot.at(10000.0).density == pytest.approx(0.411)
    mid = hot.at(11000.0).density
    assert mid == pytest.approx(math.sqrt(0.411 * 0.3315), rel=1e-12)  # geometric mean halfway
    assert hot.at(90000.0).temperature == hot.at(80000.0).temperature   # held above 80 km
    with pytest.raises(ValueError, match="accepted 1 or 10"):
        MilHdbk310("high_temperature", 5, 10)
