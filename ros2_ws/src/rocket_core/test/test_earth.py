"""WGS-84 gravity: J2 gravitation + centrifugal against Somigliana normal gravity."""
import math

from rocket_core import frames
from rocket_core.earth import WGS84_OMEGA, Wgs84Earth, somigliana


def test_somigliana_published_values():
    # physics-notes 8.2: 9.7803253359 (0 deg), 9.8061977693 (45 deg), 9.8321849378 (90 deg)
    assert abs(somigliana(0.0) - 9.7803253359) < 1e-9
    assert abs(somigliana(math.radians(45)) - 9.8061977693) < 1e-9
    assert abs(somigliana(math.radians(90)) - 9.8321849378) < 1e-9


def test_j2_plus_centrifugal_matches_normal_gravity_to_j4_truncation():
    e = Wgs84Earth()
    for lat_deg, tol in ((0, 6e-5), (30, 5e-5), (45, 6e-5), (60, 2e-5), (90, 1.3e-4)):
        r = frames.geodetic_to_ecef(math.radians(lat_deg), 0.3, 0.0)
        g = e.gravitation(r)
        w = WGS84_OMEGA
        eff = (g[0] + w * w * r[0], g[1] + w * w * r[1], g[2])
        assert abs(math.sqrt(sum(c * c for c in eff)) - somigliana(math.radians(lat_deg))) < tol
