"""Load models exchanged between nodes: what the aero and recovery nodes hand to dynamics.

The co-simulation scheme "coefficient_hold" (DESIGN.md) sends, at each exchange step
t_k, the aerodynamic coefficients at (M_k, alpha_k, beta_k, m_k) with their local
incidence slopes and damping derivatives, and the parachute drag area with its rate.
The dynamics node then re-evaluates the loads with these functions at every RK4 stage,
from the stage's own air-relative velocity and body rates. At the exchange point the
evaluation equals the aero node's own, because the aero node calls the same function.

Signs (body FRD): X = -q S C_A, Y = q S C_Y, Z = -q S C_N; moments q S d (C_l, C_m, C_n)
plus damping q S d C_xx (rate d / 2V). A statically stable vehicle has dC_N/dalpha > 0,
dC_m/dalpha < 0, dC_Y/dbeta < 0 and dC_n/dbeta > 0.
"""
from __future__ import annotations

import math
from typing import NamedTuple

from .frames import quat_to_dcm, rotate_t
from .jit import kernel


class AeroCoefficients(NamedTuple):
    """Coefficient set at one flight condition; slopes per radian of signed incidence.

    A named tuple (immutable) so that the compiled batch runner builds and reads the same type."""

    mach: float
    alpha: float
    beta: float
    s_ref: float
    d_ref: float
    ca: float
    cn: float
    cy: float
    cm: float
    cn_yaw: float
    cl_roll: float
    dca_dalpha: float
    dca_dbeta: float
    dcn_dalpha: float
    dcm_dalpha: float
    dcy_dbeta: float
    dcn_yaw_dbeta: float
    cmq: float
    cnr: float
    clp: float
    mach_clamped: bool = False


@kernel
def air_velocity_dcm(c_body_to_ref, velocity_ref, wind_ref, gust_body, turbulence_body) -> tuple:
    """Air-relative velocity of the CG in body FRD (the one place of this formula): the Earth-relative
    velocity less the mean wind, both in a reference frame (NED or ECEF) that c_body_to_ref rotates body
    vectors into, turned into body axes, less the gust and turbulence velocities (body axes)."""
    vb = rotate_t(c_body_to_ref, (velocity_ref[0] - wind_ref[0], velocity_ref[1] - wind_ref[1],
                                  velocity_ref[2] - wind_ref[2]))
    return (vb[0] - gust_body[0] - turbulence_body[0], vb[1] - gust_body[1] - turbulence_body[1],
            vb[2] - gust_body[2] - turbulence_body[2])


@kernel
def air_velocity(q_body_to_ned, velocity_ned, wind_ned, gust_body, turbulence_body) -> tuple:
    """:func:`air_velocity_dcm` of the attitude body->NED and NED velocity and wind."""
    return air_velocity_dcm(quat_to_dcm(q_body_to_ned), velocity_ned, wind_ned, gust_body, turbulence_body)


def air_velocity_body(q_body_to_ned, velocity_ned, env) -> tuple:
    """:func:`air_velocity` with the wind, gust and turbulence of an EnvironmentSample (the one place
    the aero, recovery and sensor models take the air-relative velocity from)."""
    return air_velocity(q_body_to_ned, velocity_ned, env.wind_ned, env.gust_body, env.turbulence_body)


@kernel
def incidence(v_air_body) -> tuple:
    """(airspeed [m/s], alpha [rad], beta [rad]) of an air-relative velocity in body FRD."""
    u, v, w = v_air_body
    speed = math.sqrt(u * u + v * v + w * w)
    if speed < 1e-9:
        return 0.0, 0.0, 0.0
    return speed, math.atan2(w, u), math.asin(max(-1.0, min(1.0, v / speed)))


@kernel
def aero_loads(c: AeroCoefficients, v_air_body, omega_body, rho: float) -> tuple:
    """Aerodynamic force and moment about the CG in body FRD.

    Parameters
    ----------
    c : AeroCoefficients
        Coefficients at the reference condition (alpha_k, beta_k).
    v_air_body : 3-tuple
        Air-relative velocity of the CG in body FRD [m/s].
    omega_body : 3-tuple
        Body rates p, q, r [rad/s].
    rho : float
        Air density [kg/m^3].

    Returns
    -------
    (force, moment) : tuple of 3-tuples, N and N m.
    """
    speed, alpha, beta = incidence(v_air_body)
    if speed < 1e-6:
        return (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    da = alpha - c.alpha
    db = beta - c.beta
    qs = 0.5 * rho * speed * speed * c.s_ref
    qsd = qs * c.d_ref
    k = c.d_ref / (2.0 * speed)
    ca = c.ca + c.dca_dalpha * da + c.dca_dbeta * db
    cn = c.cn + c.dcn_dalpha * da
    cy = c.cy + c.dcy_dbeta * db
    cm = c.cm + c.dcm_dalpha * da + c.cmq * omega_body[1] * k
    cnw = c.cn_yaw + c.dcn_yaw_dbeta * db + c.cnr * omega_body[2] * k
    cl = c.cl_roll + c.clp * omega_body[0] * k
    return (-qs * ca, qs * cy, -qs * cn), (qsd * cl, qsd * cm, qsd * cnw)


class ParachuteLoad(NamedTuple):
    """Drag area of the open canopies at t_k and its rate; force along the relative wind."""

    t: float
    drag_area: float
    drag_area_rate: float
    drag_area_max: float


@kernel
def parachute_force(p: ParachuteLoad, t: float, v_air_body, rho: float) -> tuple:
    """Parachute drag in body FRD at time t, F = -1/2 rho |V| V C_D S(t) (eqs 29-30)."""
    cds = p.drag_area + p.drag_area_rate * (t - p.t)
    if p.drag_area_rate > 0.0 and cds > p.drag_area_max:
        cds = p.drag_area_max
    if cds <= 0.0:
        return (0.0, 0.0, 0.0)
    u, v, w = v_air_body
    speed = math.sqrt(u * u + v * v + w * w)
    k = -0.5 * rho * speed * cds
    return (k * u, k * v, k * w)


NO_PARACHUTE = ParachuteLoad(0.0, 0.0, 0.0, 0.0)
ZERO_COEFFICIENTS = AeroCoefficients(*((0.0,) * 20), False)
