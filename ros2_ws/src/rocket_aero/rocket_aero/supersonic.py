"""Linearised supersonic theory for the body and the fins (what Barrowman lacks above Mach 1).

Body of revolution at incidence (Tsien 1938; Ashley and Landahl, *Aerodynamics of Wings and
Bodies*, section 6.5): the crossflow potential is a line of supersonic doublets on the axis,

    phi = U alpha cos(theta) Phi(x, r),
    Phi(x, r) = (1/r) int_0^{x - beta r} g(xi) (x - xi) / sqrt((x - xi)^2 - beta^2 r^2) d xi,

with g(0) = 0 at the pointed nose. Substituting x - xi = beta r cosh t gives, for a
continuous piecewise-linear g with slopes s_j,

    Phi_r = -beta^2 int_0^T g'(x - beta r cosh t) cosh^2 t dt,
    Phi_x =  beta   int_0^T g'(x - beta r cosh t) cosh t dt,     T = acosh(x / (beta r)),

both in closed form panel by panel. Tangency on the body, Phi_r(x, R(x)) = -1, is met at the
station whose Mach foot x - beta R(x) is each doublet node in turn, so the slopes follow by
marching (a lower-triangular system). The normal force per length is
dC_N/dx = 2 pi R Phi_x / A_ref per radian: the linear pressure -2 u / U alone; the
thickness-crossflow product vanishes on the surface by tangency. The theory tends to slender-body
theory as beta -> 0 (C_N,alpha = 2 [A(x) - A(0)] / A_ref, nothing on a cylinder), so the body
needs no transonic blend; above Mach 1 it moves part of the nose's lift onto the cylinder behind
it (carry-over) and the CP aft. A pointed cone gives the conical closed form
C_N,alpha = 2 sqrt(1 - b^2) / (sqrt(1 - b^2) + b^2 acosh(1/b)), b = beta tan(delta) (tested).
Where the nose is blunter than its Mach cone (the tip of an ogive or von Karman nose, where
beta R > x) the body ahead of the first collocation station keeps its slender-body lift.

Fins: thin-wing linear theory. With the leading edge supersonic (m = beta cot(Lambda_LE) >= 1)
the 2-D Ackeret slope 4/beta holds on the planform (tip Mach cones neglected, as OpenRocket drops
Busemann's tip term); with it subsonic, the delta wing's conical solution (Stewart 1946; Puckett
and Stewart 1947): C_L,alpha = 2 pi cot(Lambda) / E(sqrt(1 - m^2)), E the complete elliptic
integral of the second kind. Both meet 4/beta at m = 1 and slender-wing theory (pi AR/2) at
Mach 1. A clipped delta (tip chord > 0) is scaled between slender-wing theory's clipped/parent
ratio at m = 0 and 1 at m = 1.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.special import ellipe


def _cosh2_integral(t):
    """int_0^t cosh^2 = t/2 + sinh(2t)/4."""
    return 0.5 * t + 0.25 * np.sinh(2.0 * t)


def body_normal_force_distribution(x, r, mach: float, a_ref: float, n_nodes: int = 300):
    """Linear-theory normal-force distribution of a pointed body of revolution.

    Parameters
    ----------
    x, r : stations [m] from the nose tip (x[0] = 0, r[0] = 0) and outer radii [m], fine grid.
    mach : free-stream Mach number > 1.
    a_ref : reference area [m^2].

    Returns
    -------
    xs, dcn_dx : stations [m] and normal-force slope per metre [1/(rad m)] on A_ref; integrate
        with the trapezoidal rule for C_N,alpha and its moment. The stations ahead of the first
        collocation point carry the slender-body value 2 dA/dx / A_ref.
    """
    x = np.asarray(x, dtype=float)
    r = np.asarray(r, dtype=float)
    if mach <= 1.0:
        raise ValueError(f"linear supersonic body theory needs Mach > 1, got {mach}")
    beta = math.sqrt(mach * mach - 1.0)
    foot = x - beta * r                       # Mach foot of each station on the axis
    # collocate where the foot moves aft monotonically (the body lies inside its Mach cone)
    start = int(np.argmax(foot > 0.0))
    if start == 0 and not foot[0] > 0.0:
        raise ValueError("the body is blunter than its Mach cone everywhere")
    tail = foot[start:]
    if np.any(np.diff(tail) <= 0.0):
        raise ValueError(f"body slope exceeds the Mach angle at Mach {mach:.2f} (linear theory invalid)")
    nodes = np.linspace(0.0, tail[-1], n_nodes + 1)
    xc = np.interp(nodes[1:], tail, x[start:])   # station whose Mach foot is node i
    rc = np.interp(xc, x, r)
    slopes = np.zeros(n_nodes)
    phi_x = np.zeros(n_nodes)
    for i in range(n_nodes):
        br = beta * rc[i]
        # t at each node 0..i+1 (node i+1 is this station's foot: t = 0)
        u = np.maximum((xc[i] - nodes[: i + 2]) / br, 1.0)
        t = np.arccosh(u)
        w_r = _cosh2_integral(t[:-1]) - _cosh2_integral(t[1:])   # panel j spans t[j+1]..t[j]
        acc = float(np.dot(slopes[:i], w_r[:i]))
        slopes[i] = (1.0 / beta ** 2 - acc) / w_r[i]
        w_x = np.sinh(t[:-1]) - np.sinh(t[1:])
        phi_x[i] = beta * float(np.dot(slopes[: i + 1], w_x))
    dcn = 2.0 * math.pi * rc * phi_x / a_ref
    x_front = x[: start + 1]
    dcn_front = 2.0 * np.gradient(math.pi * r[: start + 1] ** 2, x_front) / a_ref if start > 0 else np.zeros(1)
    xs = np.concatenate([x_front, xc])
    return xs, np.concatenate([dcn_front, dcn])


def cone_normal_force_slope(mach: float, half_angle: float) -> float:
    """Closed-form linear-theory C_N,alpha of a pointed cone on its base area (conical flow)."""
    b = math.sqrt(mach * mach - 1.0) * math.tan(half_angle)
    if not 0.0 < b < 1.0:
        raise ValueError("the cone must lie inside its Mach cone")
    s = math.sqrt(1.0 - b * b)
    return 2.0 * s / (s + b * b * math.acosh(1.0 / b))


def fin_supersonic_slope(mach: float, span: float, root_chord: float, tip_chord: float,
                         sweep_length: float) -> float:
    """Linear-theory C_L,alpha [1/rad] of a fin pair's planform on its own area, Mach > 1."""
    beta = math.sqrt(mach * mach - 1.0)
    cot = span / sweep_length if sweep_length > 1e-12 else math.inf
    m = beta * cot
    if m >= 1.0:
        return 4.0 / beta
    k2 = 1.0 - m * m                          # scipy's ellipe takes the parameter k^2
    delta = 2.0 * math.pi * cot / float(ellipe(k2))
    # clipped delta: slender-wing lift goes with the span squared (pi (2s)^2 / 2)
    area = 0.5 * (root_chord + tip_chord) * span
    te_slope = (sweep_length + tip_chord - root_chord) / span   # dx/dy of the trailing edge
    span_parent = root_chord / (1.0 / cot - te_slope) if tip_chord > 0 else span
    area_parent = 0.5 * root_chord * span_parent
    ratio0 = (span ** 2 / area) / (span_parent ** 2 / area_parent)
    return delta * (ratio0 + (1.0 - ratio0) * m)
