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
3-vectors would dominate (about 10x slower measured on 3-vector operations). ``eom`` and
the RK4 pieces are kernels (rocket_core.jit): the batch runner compiles these same functions.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from rocket_core.frames import quat_to_dcm
from rocket_core.jit import kernel

SMALLEST_NORMAL = 2.2250738585072014e-308     # sys.float_info.min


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
    c = quat_to_dcm((y[6], y[7], y[8], y[9]))
    mp = mass_at(t)
    f_b, m_b = applied(t, y, c, mp)
    g = earth.gravitation((y[0], y[1], y[2]))
    r0, axis = (rail.r0, rail.axis) if rail is not None else ((0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    return eom(y, c, f_b, m_b, mp.mass, mp.ixx, mp.iyy, g, earth.omega, rail_active, r0, axis)


@kernel
def eom(y, c, f_b, m_b, mass, ixx, iyy, g, w, rail_active, rail_r0, rail_axis):
    """The equations of motion at state y with the loads, mass properties and gravitation given.

    c is the body->ECEF matrix of y's quaternion, (f_b, m_b) the non-gravitational force and
    moment about the CG in body FRD, g the gravitation at y's position, w the Earth's rate.
    Returns (dy, specific force in body FRD).
    """
    rx, ry, rz, vx, vy, vz, qw, qx, qy, qz, p, q, r = y
    inv_m = 1.0 / mass
    # body -> ECEF specific force
    fx = (c[0][0] * f_b[0] + c[0][1] * f_b[1] + c[0][2] * f_b[2]) * inv_m
    fy = (c[1][0] * f_b[0] + c[1][1] * f_b[1] + c[1][2] * f_b[2]) * inv_m
    fz = (c[2][0] * f_b[0] + c[2][1] * f_b[1] + c[2][2] * f_b[2]) * inv_m
    gx, gy, gz = g
    # -2 Omega x v - Omega x (Omega x r), Omega = (0, 0, w)
    ax = fx + gx + 2.0 * w * vy + w * w * rx
    ay = fy + gy - 2.0 * w * vx + w * w * ry
    az = fz + gz
    if rail_active:
        ux, uy, uz = rail_axis
        a_along = ax * ux + ay * uy + az * uz
        s = (rx - rail_r0[0]) * ux + (ry - rail_r0[1]) * uy + (rz - rail_r0[2]) * uz
        v_along = vx * ux + vy * uy + vz * uz
        if s <= 1e-12 and v_along <= 0.0 and a_along < 0.0:
            a_along = 0.0
        ax, ay, az = a_along * ux, a_along * uy, a_along * uz
        dq0 = dq1 = dq2 = dq3 = 0.0
        dw0 = dw1 = dw2 = 0.0
    else:
        # rate relative to ECEF: omega - C_eb^T Omega
        pe = p - c[2][0] * w
        qe = q - c[2][1] * w
        re = r - c[2][2] * w
        dq0 = 0.5 * (-qx * pe - qy * qe - qz * re)
        dq1 = 0.5 * (qw * pe + qy * re - qz * qe)
        dq2 = 0.5 * (qw * qe - qx * re + qz * pe)
        dq3 = 0.5 * (qw * re + qx * qe - qy * pe)
        izz = iyy
        dw0 = (m_b[0] - (izz - iyy) * q * r) / ixx
        dw1 = (m_b[1] - (ixx - izz) * r * p) / iyy
        dw2 = (m_b[2] - (iyy - ixx) * p * q) / izz
    # specific force (what an accelerometer at the CG senses), body FRD:
    # a_inertial - g = v' + 2 Omega x v + Omega x (Omega x r) - g
    sx = ax - 2.0 * w * vy - w * w * rx - gx
    sy = ay + 2.0 * w * vx - w * w * ry - gy
    sz = az - gz
    sf = (c[0][0] * sx + c[1][0] * sy + c[2][0] * sz,
          c[0][1] * sx + c[1][1] * sy + c[2][1] * sz,
          c[0][2] * sx + c[1][2] * sy + c[2][2] * sz)
    return (vx, vy, vz, ax, ay, az, dq0, dq1, dq2, dq3, dw0, dw1, dw2), sf


@kernel
def rk4_stage(y, k, a):
    """y + a k for 13-state tuples (an RK4 stage point)."""
    return (y[0] + a * k[0], y[1] + a * k[1], y[2] + a * k[2], y[3] + a * k[3], y[4] + a * k[4],
            y[5] + a * k[5], y[6] + a * k[6], y[7] + a * k[7], y[8] + a * k[8], y[9] + a * k[9],
            y[10] + a * k[10], y[11] + a * k[11], y[12] + a * k[12])


@kernel
def rk4_combine(y, k1, k2, k3, k4, h):
    """The RK4 update (eq. 8) of a 13-state with its quaternion renormalised."""
    h6, h3 = h / 6.0, h / 3.0
    q0 = y[6] + h6 * (k1[6] + k4[6]) + h3 * (k2[6] + k3[6])
    q1 = y[7] + h6 * (k1[7] + k4[7]) + h3 * (k2[7] + k3[7])
    q2 = y[8] + h6 * (k1[8] + k4[8]) + h3 * (k2[8] + k3[8])
    q3 = y[9] + h6 * (k1[9] + k4[9]) + h3 * (k2[9] + k3[9])
    n = math.sqrt(q0 ** 2 + q1 ** 2 + q2 ** 2 + q3 ** 2)
    return (y[0] + h6 * (k1[0] + k4[0]) + h3 * (k2[0] + k3[0]),
            y[1] + h6 * (k1[1] + k4[1]) + h3 * (k2[1] + k3[1]),
            y[2] + h6 * (k1[2] + k4[2]) + h3 * (k2[2] + k3[2]),
            y[3] + h6 * (k1[3] + k4[3]) + h3 * (k2[3] + k3[3]),
            y[4] + h6 * (k1[4] + k4[4]) + h3 * (k2[4] + k3[4]),
            y[5] + h6 * (k1[5] + k4[5]) + h3 * (k2[5] + k3[5]),
            q0 / n, q1 / n, q2 / n, q3 / n,
            flush_subnormal(y[10] + h6 * (k1[10] + k4[10]) + h3 * (k2[10] + k3[10])),
            flush_subnormal(y[11] + h6 * (k1[11] + k4[11]) + h3 * (k2[11] + k3[11])),
            flush_subnormal(y[12] + h6 * (k1[12] + k4[12]) + h3 * (k2[12] + k3[12])))


@kernel
def flush_subnormal(x):
    """x, or a zero of its sign where |x| is below the smallest normal double (2.2e-308): a body rate that the
    damping alone takes down decays geometrically into the subnormal range (the roll rate under the parachutes,
    -2.5e-323 rad/s at 100 s), where every operation on it costs an Intel CPU a microcode assist (the compiled
    flight ran twice as slow under the parachutes). Such a rate is zero to every physical purpose: beside a
    normal number it vanishes in the rounding, so the flight is otherwise bit for bit the same (tested)."""
    if x != 0.0 and abs(x) < SMALLEST_NORMAL:
        return math.copysign(0.0, x)
    return x


@kernel
def rk4_mean(a1, a2, a3, a4):
    """RK4-weighted mean of a 3-vector over the step (the specific force the IMU integrates)."""
    return ((a1[0] + 2.0 * a2[0] + 2.0 * a3[0] + a4[0]) / 6.0,
            (a1[1] + 2.0 * a2[1] + 2.0 * a3[1] + a4[1]) / 6.0,
            (a1[2] + 2.0 * a2[2] + 2.0 * a3[2] + a4[2]) / 6.0)


def rk4_step(f, t, y, h):
    """One classical Runge-Kutta step of y' = f(t, y) with f returning (dy, aux).

    Returns
    -------
    (y_next, aux_mean) : the state at t + h (quaternion renormalised) and the
        RK4-weighted mean of the auxiliary output (specific force) over the step.
    """
    k1, a1 = f(t, y)
    k2, a2 = f(t + 0.5 * h, rk4_stage(y, k1, 0.5 * h))
    k3, a3 = f(t + 0.5 * h, rk4_stage(y, k2, 0.5 * h))
    k4, a4 = f(t + h, rk4_stage(y, k3, h))
    return rk4_combine(y, k1, k2, k3, k4, h), rk4_mean(a1, a2, a3, a4)
