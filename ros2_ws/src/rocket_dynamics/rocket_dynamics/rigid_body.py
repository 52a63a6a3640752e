"""6-DoF rigid-body equations of motion in the rotating ECEF frame, and RK4 (eq. 8).

State y (13 floats): ECEF position r [m], Earth-relative velocity v in ECEF axes [m/s],
attitude quaternion q body->ECEF [w, x, y, z], inertial body rate omega in FRD [rad/s].

    r' = v
    v' = C_eb F/m + g(r) - 2 Omega x v - Omega x (Omega x r)
    q' = 1/2 q * (0, omega - C_eb^T Omega)
    I omega' = M - omega x (I omega)          (I diagonal, axisymmetric vehicle)

F and M are the non-gravitational force and the moment about the CG in body FRD.
On the launch rail the motion is restricted to the rail axis (Earth-fixed), the
attitude is held and the vehicle cannot move backwards off the pad.
Pure Python scalar code: this is the inner loop, where numpy's per-call overhead on
3-vectors would dominate (about 10x slower measured on 3-vector operations).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from rocket_core.frames import quat_to_dcm


@dataclass(frozen=True)
class Rail:
    """Launch rail: Earth-fixed start point of the CG, unit axis (ECEF) and travel length."""

    r0: tuple
    axis: tuple
    length: float


def derivative(t, y, earth, mass_at, applied, rail_active, rail):
    """Right-hand side of the equations of motion.

    Parameters
    ----------
    t : float
        Time [s].
    y : tuple of 13 floats
        State (see module docstring).
    earth : object with ``gravitation(r)`` and ``omega``
        Earth model.
    mass_at : callable t -> MassProperties
    applied : callable (t, y, dcm_body_to_ecef, mass_props) -> (force_body, moment_body)
        All non-gravitational loads (thrust, aero, parachute) in body FRD about the CG.
    rail_active : bool
        Apply the rail constraint.
    rail : Rail or None

    Returns
    -------
    (dy, specific_force_body) : tuple of 13 floats, 3-tuple [m/s^2]
    """
    rx, ry, rz, vx, vy, vz, qw, qx, qy, qz, p, q, r = y
    c = quat_to_dcm((qw, qx, qy, qz))
    mp = mass_at(t)
    f_b, m_b = applied(t, y, c, mp)
    inv_m = 1.0 / mp.mass
    # body -> ECEF specific force
    fx = (c[0][0] * f_b[0] + c[0][1] * f_b[1] + c[0][2] * f_b[2]) * inv_m
    fy = (c[1][0] * f_b[0] + c[1][1] * f_b[1] + c[1][2] * f_b[2]) * inv_m
    fz = (c[2][0] * f_b[0] + c[2][1] * f_b[1] + c[2][2] * f_b[2]) * inv_m
    gx, gy, gz = earth.gravitation((rx, ry, rz))
    w = earth.omega
    # -2 Omega x v - Omega x (Omega x r), Omega = (0, 0, w)
    ax = fx + gx + 2.0 * w * vy + w * w * rx
    ay = fy + gy - 2.0 * w * vx + w * w * ry
    az = fz + gz
    if rail_active:
        ux, uy, uz = rail.axis
        a_along = ax * ux + ay * uy + az * uz
        s = (rx - rail.r0[0]) * ux + (ry - rail.r0[1]) * uy + (rz - rail.r0[2]) * uz
        v_along = vx * ux + vy * uy + vz * uz
        if s <= 1e-12 and v_along <= 0.0 and a_along < 0.0:
            a_along = 0.0
        ax, ay, az = a_along * ux, a_along * uy, a_along * uz
        dq = (0.0, 0.0, 0.0, 0.0)
        dw = (0.0, 0.0, 0.0)
    else:
        # rate relative to ECEF: omega - C_eb^T Omega
        pe = p - c[2][0] * w
        qe = q - c[2][1] * w
        re = r - c[2][2] * w
        dq = (0.5 * (-qx * pe - qy * qe - qz * re),
              0.5 * (qw * pe + qy * re - qz * qe),
              0.5 * (qw * qe - qx * re + qz * pe),
              0.5 * (qw * re + qx * qe - qy * pe))
        ixx, iyy = mp.ixx, mp.iyy
        izz = iyy
        dw = ((m_b[0] - (izz - iyy) * q * r) / ixx,
              (m_b[1] - (ixx - izz) * r * p) / iyy,
              (m_b[2] - (iyy - ixx) * p * q) / izz)
    # specific force (what an accelerometer at the CG senses), body FRD:
    # a_inertial - g = v' + 2 Omega x v + Omega x (Omega x r) - g
    sx = ax - 2.0 * w * vy - w * w * rx - gx
    sy = ay + 2.0 * w * vx - w * w * ry - gy
    sz = az - gz
    sf = (c[0][0] * sx + c[1][0] * sy + c[2][0] * sz,
          c[0][1] * sx + c[1][1] * sy + c[2][1] * sz,
          c[0][2] * sx + c[1][2] * sy + c[2][2] * sz)
    return (vx, vy, vz, ax, ay, az) + dq + dw, sf


# Classical RK4 tableau (eq. 8), as class data in the scipy.integrate manner.
RK4_C = (0.0, 0.5, 0.5, 1.0)
RK4_B = (1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0)


def rk4_step(f, t, y, h):
    """One classical Runge-Kutta step of y' = f(t, y) with f returning (dy, aux).

    Returns
    -------
    (y_next, aux_mean) : the state at t + h (quaternion renormalised) and the
        RK4-weighted mean of the auxiliary output (specific force) over the step.
    """
    k1, a1 = f(t, y)
    y2 = tuple(yi + 0.5 * h * ki for yi, ki in zip(y, k1))
    k2, a2 = f(t + 0.5 * h, y2)
    y3 = tuple(yi + 0.5 * h * ki for yi, ki in zip(y, k2))
    k3, a3 = f(t + 0.5 * h, y3)
    y4 = tuple(yi + h * ki for yi, ki in zip(y, k3))
    k4, a4 = f(t + h, y4)
    h6, h3 = h / 6.0, h / 3.0
    yn = [yi + h6 * (a + d) + h3 * (b + cc) for yi, a, b, cc, d in zip(y, k1, k2, k3, k4)]
    n = math.sqrt(yn[6] ** 2 + yn[7] ** 2 + yn[8] ** 2 + yn[9] ** 2)
    yn[6] /= n
    yn[7] /= n
    yn[8] /= n
    yn[9] /= n
    aux = tuple((a + 2.0 * b + 2.0 * cc + d) / 6.0 for a, b, cc, d in zip(a1, a2, a3, a4))
    return tuple(yn), aux


METHODS = {"rk4": rk4_step}
