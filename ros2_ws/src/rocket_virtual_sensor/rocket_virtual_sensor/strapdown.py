"""ECEF strapdown mechanisation of one IMU stream, and the 3 x 3 float arithmetic it runs on.

Eight samples per exchange step (the EKF's and the dead reckoning's) run in the sensor node's loop, so the
per-sample work is written on Python floats: 3 x 3 matrices as row tuples, as rocket_core.frames does;
numpy's per-call cost on 3-vectors is larger than the arithmetic itself. ``skew`` and ``cross3`` return
numpy arrays for the filter's matrix algebra (rocket_virtual_sensor.navigation).
"""
from __future__ import annotations

import math

import numpy as np


def cross3(a, b):
    """a x b of two 3-vectors (numpy's cross costs more than the rest of a strapdown sample)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def skew(v):
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


I3 = np.eye(3)


def rotvec_to_dcm(phi) -> tuple:
    """The rotation matrix (row tuples) of the rotation vector phi [rad] (Rodrigues):
    I + A [phi x] + B [phi x]^2, A = sin(a)/a, B = (1 - cos a)/a^2, a = |phi|."""
    x, y, z = float(phi[0]), float(phi[1]), float(phi[2])
    a2 = x * x + y * y + z * z
    if a2 < 1e-8:                    # a < 1e-4: the series to a^4, error below 1e-19
        A = 1.0 - a2 / 6.0 * (1.0 - a2 / 20.0)
        B = 0.5 - a2 / 24.0 * (1.0 - a2 / 30.0)
    else:
        a = math.sqrt(a2)
        A = math.sin(a) / a
        h = math.sin(0.5 * a)
        B = 2.0 * h * h / a2         # (1 - cos a) / a^2 without the cancellation
    bxy, bxz, byz = B * x * y, B * x * z, B * y * z
    return ((1.0 - B * (y * y + z * z), bxy - A * z, bxz + A * y),
            (bxy + A * z, 1.0 - B * (x * x + z * z), byz - A * x),
            (bxz - A * y, byz + A * x, 1.0 - B * (x * x + y * y)))


def matmul3(a, b) -> tuple:
    """a b of two 3 x 3 matrices (row tuples)."""
    (a00, a01, a02), (a10, a11, a12), (a20, a21, a22) = a
    (b00, b01, b02), (b10, b11, b12), (b20, b21, b22) = b
    return ((a00 * b00 + a01 * b10 + a02 * b20, a00 * b01 + a01 * b11 + a02 * b21, a00 * b02 + a01 * b12 + a02 * b22),
            (a10 * b00 + a11 * b10 + a12 * b20, a10 * b01 + a11 * b11 + a12 * b21, a10 * b02 + a11 * b12 + a12 * b22),
            (a20 * b00 + a21 * b10 + a22 * b20, a20 * b01 + a21 * b11 + a22 * b21, a20 * b02 + a21 * b12 + a22 * b22))


def orthonormalize(c) -> tuple:
    """The rotation nearest a 3 x 3 matrix that is one to rounding or a small drift (its polar factor,
    what the SVD's U V^T gives): Newton-Schulz steps C <- C (3 I - C^T C) / 2, each squaring the
    departure from orthogonality, until C^T C is I to 1e-15 (one step for the strapdown's drift).
    c: row tuples of floats."""
    for _ in range(8):
        ct = tuple(zip(*c))
        m = matmul3(ct, c)
        e = max(abs(m[0][0] - 1.0), abs(m[1][1] - 1.0), abs(m[2][2] - 1.0), abs(m[0][1]), abs(m[0][2]), abs(m[1][2]))
        if e > 0.1:
            raise ValueError(f"orthonormalize: the matrix is {e:.3g} away from a rotation (accepted: a rotation "
                             "to within 0.1, e.g. an attitude after rounding and drift)")
        if e < 1e-15:
            break
        k = ((1.5 - 0.5 * m[0][0], -0.5 * m[0][1], -0.5 * m[0][2]),
             (-0.5 * m[1][0], 1.5 - 0.5 * m[1][1], -0.5 * m[1][2]),
             (-0.5 * m[2][0], -0.5 * m[2][1], 1.5 - 0.5 * m[2][2]))
        c = matmul3(c, k)
    return c


class Strapdown:
    """ECEF strapdown mechanisation of one IMU stream.

    The state is kept as Python floats (``_p``, ``_v``: 3-tuples, ``_c``: body -> ECEF, row tuples);
    ``p``, ``v`` and ``c`` read and set it as numpy arrays for the filter's matrix algebra.
    """

    def __init__(self, earth, p, v, c_be):
        self.earth = earth
        self.p, self.v, self.c = p, v, c_be
        self.omega = float(earth.omega)                      # the configured rate (0: earth.rotation false)
        self.w_ie = np.array([0.0, 0.0, self.omega])
        self._earth_turn = {}

    p = property(lambda self: np.array(self._p), lambda self, x: setattr(self, "_p", tuple(map(float, x))))
    v = property(lambda self: np.array(self._v), lambda self, x: setattr(self, "_v", tuple(map(float, x))))
    c = property(lambda self: np.array(self._c),
                 lambda self, m: setattr(self, "_c", tuple(tuple(map(float, row)) for row in m)))

    def propagate(self, f_b, w_b, dt):
        """One sample: f_b, w_b corrected specific force [m/s^2] and inertial rate [rad/s] in the body
        (3-sequences). Returns the acceleration in ECEF (3-tuple): the specific force through the mean
        attitude over the sample, J2 gravitation, centrifugal and Coriolis terms (Earth rate about z)."""
        c0 = self._c
        turn = self._earth_turn.get(dt)
        if turn is None:
            turn = self._earth_turn[dt] = rotvec_to_dcm((0.0, 0.0, -self.omega * dt))
        c1 = self._c = matmul3(turn, matmul3(c0, rotvec_to_dcm((w_b[0] * dt, w_b[1] * dt, w_b[2] * dt))))
        fx, fy, fz = f_b
        px, py, pz = self._p
        vx, vy, vz = self._v
        gx, gy, gz = self.earth.gravitation(self._p)
        om = self.omega
        om2 = om * om
        ax = 0.5 * ((c0[0][0] + c1[0][0]) * fx + (c0[0][1] + c1[0][1]) * fy + (c0[0][2] + c1[0][2]) * fz) \
            + gx + om2 * px + 2.0 * om * vy
        ay = 0.5 * ((c0[1][0] + c1[1][0]) * fx + (c0[1][1] + c1[1][1]) * fy + (c0[1][2] + c1[1][2]) * fz) \
            + gy + om2 * py - 2.0 * om * vx
        az = 0.5 * ((c0[2][0] + c1[2][0]) * fx + (c0[2][1] + c1[2][1]) * fy + (c0[2][2] + c1[2][2]) * fz) + gz
        nx, ny, nz = vx + ax * dt, vy + ay * dt, vz + az * dt
        self._p = (px + 0.5 * (vx + nx) * dt, py + 0.5 * (vy + ny) * dt, pz + 0.5 * (vz + nz) * dt)
        self._v = (nx, ny, nz)
        return (ax, ay, az)

    def renormalize(self):
        self._c = orthonormalize(self._c)
