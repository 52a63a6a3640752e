"""Frames and geodesy against independent references (pymap3d, the paper's eq. 3 DCM)."""
import math

import numpy as np
import pymap3d
import pytest

from rocket_core import frames


def euler_dcm_paper_eq3(phi, theta, psi):
    """Body -> NED DCM written out as the paper's eq. 3 (3-2-1 Euler angles)."""
    c, s = math.cos, math.sin
    return np.array([
        [c(theta) * c(psi), -c(phi) * s(psi) + s(phi) * s(theta) * c(psi), s(phi) * s(psi) + c(phi) * s(theta) * c(psi)],
        [c(theta) * s(psi), c(phi) * c(psi) + s(phi) * s(theta) * s(psi), -s(phi) * c(psi) + c(phi) * s(theta) * s(psi)],
        [-s(theta), s(phi) * c(theta), c(phi) * c(theta)],
    ])


@pytest.mark.parametrize("angles", [(0.1, 0.2, 0.3), (-1.0, 1.4, 2.5), (2.9, -0.7, -3.0), (0.0, math.radians(85), 0.0)])
def test_quaternion_dcm_matches_paper_eq3(angles):
    q = frames.quat_from_euler(*angles)
    np.testing.assert_allclose(np.array(frames.quat_to_dcm(q)), euler_dcm_paper_eq3(*angles), atol=1e-14)
    np.testing.assert_allclose(frames.quat_to_euler(q), angles, atol=1e-12)


def test_dcm_to_quat_round_trip():
    rng = np.random.default_rng(1)
    for _ in range(200):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        if q[0] < 0:
            q = -q
        np.testing.assert_allclose(frames.dcm_to_quat(frames.quat_to_dcm(tuple(q))), q, atol=1e-12)


def test_geodetic_ecef_round_trip_matches_pymap3d():
    rng = np.random.default_rng(2)
    for _ in range(300):
        lat, lon, h = rng.uniform(-89.9, 89.9), rng.uniform(-180, 180), rng.uniform(-1000, 1.0e6)
        x, y, z = frames.geodetic_to_ecef(math.radians(lat), math.radians(lon), h)
        np.testing.assert_allclose((x, y, z), pymap3d.geodetic2ecef(lat, lon, h), rtol=0, atol=1e-6)
        la, lo, hh = frames.ecef_to_geodetic(x, y, z)
        assert abs(math.degrees(la) - lat) < 1e-10 and abs(math.degrees(lo) - lon) < 1e-10
        assert abs(hh - h) < 1e-6


def test_ned_to_ecef_matches_pymap3d():
    lat, lon = -36.85, 143.75
    c = np.array(frames.dcm_ned_to_ecef(math.radians(lat), math.radians(lon)))
    for v in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [3, -2, 5]):
        e, n, u = v[1], v[0], -v[2]
        np.testing.assert_allclose(c @ np.array(v, float), pymap3d.enu2ecefv(e, n, u, lat, lon), atol=1e-12)


def test_rep103_attitude_conversion():
    # body FRD level and pointing north in NED -> FLU pointing north in ENU is yaw +90 deg about z (REP-103)
    q = frames.quat_frd_ned_to_flu_enu((1.0, 0.0, 0.0, 0.0))
    r = np.array(frames.quat_to_dcm(q))
    np.testing.assert_allclose(r @ [1, 0, 0], [0, 1, 0], atol=1e-15)   # nose (x) -> north = ENU y
    np.testing.assert_allclose(r @ [0, 1, 0], [-1, 0, 0], atol=1e-15)  # FLU left -> west
    np.testing.assert_allclose(r @ [0, 0, 1], [0, 0, 1], atol=1e-15)   # FLU up -> up
    # a general attitude: the same physical vector expressed both ways
    rng = np.random.default_rng(3)
    for _ in range(50):
        qb = rng.normal(size=4)
        qb /= np.linalg.norm(qb)
        v_frd = rng.normal(size=3)
        v_ned = np.array(frames.quat_to_dcm(tuple(qb))) @ v_frd
        v_enu = np.array(frames.ned_to_enu(v_ned))
        rf = np.array(frames.quat_to_dcm(frames.quat_frd_ned_to_flu_enu(tuple(qb))))
        np.testing.assert_allclose(rf @ np.array(frames.frd_to_flu(v_frd)), v_enu, atol=1e-12)
