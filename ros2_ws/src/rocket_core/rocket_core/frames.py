"""Frames, rotations and geodesy: the one place where conversions live.

Conventions
-----------
* Quaternions are ``[w, x, y, z]`` (scalar first) and rotate body vectors into the
  reference frame: ``v_ref = R(q) @ v_body``. With the paper's Siouris notation
  (A, B, C vector part, D scalar) ``R(q)`` is eq. 6.
* Internal frames follow the paper: body FRD (x nose, y starboard, z down), local NED,
  ECEF (WGS-84). At the ROS boundary REP-103: body FLU, world ENU.
* Scalar hot-path functions work on tuples of floats (no numpy) because the 6-DoF
  inner loop calls them on 3-vectors, where numpy's per-call overhead dominates.
"""
from __future__ import annotations

import math


from .jit import kernel

# WGS-84 defining constants (NIMA TR8350.2)
WGS84_A = 6378137.0
WGS84_F = 1.0 / 298.257223563
WGS84_B = WGS84_A * (1.0 - WGS84_F)
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)
WGS84_EP2 = WGS84_E2 / (1.0 - WGS84_E2)


# --------------------------------------------------------------------------- quaternions
@kernel
def quat_to_dcm(q):
    """Rotation matrix R(q) (3x3 nested tuples) with v_ref = R v_body; q = [w, x, y, z]."""
    w, x, y, z = q
    return (
        (w * w + x * x - y * y - z * z, 2.0 * (x * y - w * z), 2.0 * (x * z + w * y)),
        (2.0 * (x * y + w * z), w * w - x * x + y * y - z * z, 2.0 * (y * z - w * x)),
        (2.0 * (x * z - w * y), 2.0 * (y * z + w * x), w * w - x * x - y * y + z * z),
    )


@kernel
def dcm_to_quat(m) -> tuple:
    """Quaternion [w, x, y, z] (w >= 0) of a proper rotation matrix (Shepperd's method)."""
    m00, m01, m02 = float(m[0][0]), float(m[0][1]), float(m[0][2])
    m10, m11, m12 = float(m[1][0]), float(m[1][1]), float(m[1][2])
    m20, m21, m22 = float(m[2][0]), float(m[2][1]), float(m[2][2])
    tr = m00 + m11 + m22
    if tr > 0:
        s = 2.0 * math.sqrt(1.0 + tr)
        q = (0.25 * s, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s)
    elif m00 > m11 and m00 > m22:
        s = 2.0 * math.sqrt(1.0 + m00 - m11 - m22)
        q = ((m21 - m12) / s, 0.25 * s, (m01 + m10) / s, (m02 + m20) / s)
    elif m11 > m22:
        s = 2.0 * math.sqrt(1.0 + m11 - m00 - m22)
        q = ((m02 - m20) / s, (m01 + m10) / s, 0.25 * s, (m12 + m21) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + m22 - m00 - m11)
        q = ((m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, 0.25 * s)
    if q[0] < 0:
        q = (-q[0], -q[1], -q[2], -q[3])
    n = math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    return (q[0] / n, q[1] / n, q[2] / n, q[3] / n)


@kernel
def quat_mul(a, b) -> tuple:
    """Hamilton product a * b of [w, x, y, z] quaternions."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


def quat_conj(q) -> tuple:
    return (q[0], -q[1], -q[2], -q[3])


def quat_from_euler(roll, pitch, yaw) -> tuple:
    """Quaternion body->NED from 3-2-1 Euler angles (yaw psi, pitch theta, roll phi) [rad]."""
    cr, sr = math.cos(0.5 * roll), math.sin(0.5 * roll)
    cp, sp = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    cy, sy = math.cos(0.5 * yaw), math.sin(0.5 * yaw)
    return (
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    )


def quat_to_euler(q) -> tuple:
    """3-2-1 Euler angles (roll, pitch, yaw) [rad] of a body->NED quaternion."""
    w, x, y, z = q
    roll = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    s = max(-1.0, min(1.0, 2.0 * (w * y - z * x)))
    pitch = math.asin(s)
    yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    return roll, pitch, yaw


@kernel
def rotate(m, v) -> tuple:
    """m @ v for a 3x3 nested tuple and a 3-vector."""
    return (
        m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
        m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
        m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
    )


@kernel
def rotate_t(m, v) -> tuple:
    """m.T @ v for a 3x3 nested tuple and a 3-vector."""
    return (
        m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
        m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
        m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2],
    )


@kernel
def transpose(a) -> tuple:
    return ((a[0][0], a[1][0], a[2][0]), (a[0][1], a[1][1], a[2][1]), (a[0][2], a[1][2], a[2][2]))


# --------------------------------------------------------------------------- geodesy
@kernel
def geodetic_to_ecef(lat_rad: float, lon_rad: float, h_m: float) -> tuple:
    """WGS-84 geodetic (lat, lon [rad], ellipsoidal height [m]) to ECEF [m]."""
    sl, cl = math.sin(lat_rad), math.cos(lat_rad)
    n = WGS84_A / math.sqrt(1.0 - WGS84_E2 * sl * sl)
    return ((n + h_m) * cl * math.cos(lon_rad), (n + h_m) * cl * math.sin(lon_rad),
            (n * (1.0 - WGS84_E2) + h_m) * sl)


@kernel
def ecef_to_geodetic(x: float, y: float, z: float) -> tuple:
    """ECEF [m] to WGS-84 geodetic (lat, lon [rad], h [m]).

    Bowring's initial value followed by two Newton-like refinements; better than 1e-9 m
    from -1 km to 1000 km altitude. Hand-written because pymap3d's scalar path costs
    ~110 us per call, too slow for the 6-DoF inner loop (physics-notes 8.3).
    """
    lon = math.atan2(y, x)
    p = math.hypot(x, y)
    if p < 1e-9:
        lat = math.copysign(0.5 * math.pi, z)
        return lat, lon, abs(z) - WGS84_B
    theta = math.atan2(z * WGS84_A, p * WGS84_B)
    st, ct = math.sin(theta), math.cos(theta)
    lat = math.atan2(z + WGS84_EP2 * WGS84_B * st ** 3, p - WGS84_E2 * WGS84_A * ct ** 3)
    for _ in range(2):
        sl = math.sin(lat)
        n = WGS84_A / math.sqrt(1.0 - WGS84_E2 * sl * sl)
        h = p / math.cos(lat) - n if abs(lat) < 1.3 else z / sl - n * (1.0 - WGS84_E2)
        lat = math.atan2(z, p * (1.0 - WGS84_E2 * n / (n + h)))
    sl = math.sin(lat)
    n = WGS84_A / math.sqrt(1.0 - WGS84_E2 * sl * sl)
    h = p / math.cos(lat) - n if abs(lat) < 1.3 else z / sl - n * (1.0 - WGS84_E2)
    return lat, lon, h


@kernel
def dcm_ned_to_ecef(lat_rad: float, lon_rad: float) -> tuple:
    """C_e_n: v_ecef = C_e_n @ v_ned at geodetic (lat, lon)."""
    sl, cl = math.sin(lat_rad), math.cos(lat_rad)
    so, co = math.sin(lon_rad), math.cos(lon_rad)
    return (
        (-sl * co, -so, -cl * co),
        (-sl * so, co, -cl * so),
        (cl, 0.0, -sl),
    )


# --------------------------------------------------------------------------- ROS boundary (REP-103)
# FRD <-> FLU: rotation of pi about x. NED <-> ENU: swap x/y, negate z.
def frd_to_flu(v) -> tuple:
    """Body vector from FRD (paper) to FLU (REP-103)."""
    return (v[0], -v[1], -v[2])


def ned_to_enu(v) -> tuple:
    """World vector from NED to ENU (REP-103)."""
    return (v[1], v[0], -v[2])


_Q_FLU_TO_FRD = (0.0, 1.0, 0.0, 0.0)   # rotation of pi about x
_Q_ENU_TO_NED = (0.0, math.sqrt(0.5), math.sqrt(0.5), 0.0)  # swap x/y, flip z


def quat_frd_ned_to_flu_enu(q_body_to_ned) -> tuple:
    """Attitude body(FRD)->NED to body(FLU)->ENU, as [w, x, y, z].

    q_flu->enu = q_ned->enu * q_frd->ned * q_flu->frd; both fixed rotations are their own
    inverses up to sign.
    """
    q = quat_mul(quat_mul(_Q_ENU_TO_NED, q_body_to_ned), _Q_FLU_TO_FRD)
    if q[0] < 0:
        q = tuple(-c for c in q)
    return q
