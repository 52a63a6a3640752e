"""Earth models: gravitation and rotation in ECEF.

``Wgs84Earth`` uses point mass + J2 gravitation (physics-notes 8.2) and the WGS-84
rotation rate; the centrifugal and Coriolis terms are applied by the equations of
motion in the rotating ECEF frame, so gravitation here excludes them.
``SphericalEarth`` is the paper's spherical model (point mass, mean radius) kept for
comparison. ``UniformGravity`` (no rotation, constant vector) exists for analytic tests.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from .frames import WGS84_A, WGS84_F
from .jit import kernel

WGS84_GM = 3.986004418e14          # m^3/s^2
WGS84_OMEGA = 7.292115e-5          # rad/s
WGS84_J2 = 1.08263e-3              # physics-notes 8.1 (read value)
WGS84_GAMMA_E = 9.7803253359       # normal gravity at the equator, m/s^2
WGS84_GAMMA_P = 9.8321849378       # at the pole
WGS84_K = 0.00193185265241
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)
MEAN_RADIUS_M = 6371008.8          # IUGG mean radius, spherical model


@dataclass(frozen=True)
class Wgs84Earth:
    """WGS-84 ellipsoid, J2 gravitation, rotating at omega [rad/s] about ECEF z."""

    omega: float = WGS84_OMEGA
    spherical: bool = False

    def gravitation(self, r) -> tuple:
        """Gravitational acceleration (no centrifugal part) at ECEF position r [m] -> m/s^2."""
        return gravitation(r[0], r[1], r[2], self.spherical)


@kernel
def gravitation(x: float, y: float, z: float, spherical: bool) -> tuple:
    """Point-mass (spherical) or point-mass + J2 gravitation at ECEF (x, y, z) [m] -> m/s^2."""
    r2 = x * x + y * y + z * z
    rn = math.sqrt(r2)
    k = -WGS84_GM / (r2 * rn)
    if spherical:
        return (k * x, k * y, k * z)
    c = 1.5 * WGS84_J2 * (WGS84_A * WGS84_A) / r2
    zz = 5.0 * z * z / r2
    f = 1.0 + c * (1.0 - zz)
    return (k * x * f, k * y * f, k * z * (1.0 + c * (3.0 - zz)))


@dataclass(frozen=True)
class UniformGravity:
    """Constant gravitation vector in a non-rotating frame: for closed-form tests only."""

    g_vector: tuple = (0.0, 0.0, -9.80665)
    omega: float = 0.0

    def gravitation(self, r) -> tuple:
        return self.g_vector


def somigliana(lat_rad: float) -> float:
    """WGS-84 normal gravity on the ellipsoid (gravitation + centrifugal), m/s^2."""
    s2 = math.sin(lat_rad) ** 2
    return WGS84_GAMMA_E * (1.0 + WGS84_K * s2) / math.sqrt(1.0 - WGS84_E2 * s2)


def earth_from_config(cfg) -> Wgs84Earth:
    """Build the Earth model named by ``cfg.earth`` (model, rotation)."""
    omega = WGS84_OMEGA if cfg.earth.rotation else 0.0
    return Wgs84Earth(omega=omega, spherical=(cfg.earth.model == "spherical"))


WGS84_M = 0.00344978650684   # omega^2 a^2 b / GM (physics-notes 8.1, computed)


def normal_gravity(lat_rad: float, h_m: float) -> float:
    """WGS-84 normal gravity at height h above the ellipsoid (NIMA TR8350.2 eq. 4-3), m/s^2."""
    s2 = math.sin(lat_rad) ** 2
    return somigliana(lat_rad) * (1.0 - 2.0 / WGS84_A * (1.0 + WGS84_F + WGS84_M - 2.0 * WGS84_F * s2) * h_m
                                  + 3.0 / WGS84_A ** 2 * h_m * h_m)
