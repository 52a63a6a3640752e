"""Analytic checks of the 6-DoF core: ballistic closed form, torque-free precession,
quaternion norm, Kepler orbit and RK4's convergence order."""
import math

import numpy as np
from pytest import approx

from rocket_core.earth import UniformGravity, Wgs84Earth
from rocket_dynamics.mass import MassProperties
from rocket_dynamics.rigid_body import derivative, rk4_step

ZERO = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))


def integrate(y0, t_end, h, earth, mp, applied=lambda *a: ZERO):
    f = lambda t, y: derivative(t, y, earth, lambda t: mp, applied, False, None)  # noqa: E731
    y = tuple(y0)
    n = int(round(t_end / h))
    for i in range(n):
        y, _ = rk4_step(f, i * h, y, h)
    return np.array(y)


def test_vacuum_ballistic_flight_matches_closed_form():
    g = (0.0, 0.0, -9.80665)
    earth = UniformGravity(g)
    mp = MassProperties(20.0, 1.0, 0.1, 10.0)
    r0, v0 = np.array([10.0, -5.0, 100.0]), np.array([120.0, 30.0, 400.0])
    y0 = tuple(r0) + tuple(v0) + (1.0, 0.0, 0.0, 0.0) + (0.0, 0.0, 0.0)
    t = 60.0
    y = integrate(y0, t, 0.05, earth, mp)
    np.testing.assert_allclose(y[:3], r0 + v0 * t + 0.5 * np.array(g) * t * t, rtol=0, atol=1e-8)
    np.testing.assert_allclose(y[3:6], v0 + np.array(g) * t, rtol=0, atol=1e-10)


def torque_free_state(w0, t, ixx, it):
    """Analytic body rates of a torque-free axisymmetric body (Ixx about the symmetry axis)."""
    lam = (ixx - it) / it * w0[0]
    c, s = math.cos(lam * t), math.sin(lam * t)
    return np.array([w0[0], w0[1] * c - w0[2] * s, w0[1] * s + w0[2] * c])


def test_torque_free_precession_and_quaternion_norm():
    earth = UniformGravity((0.0, 0.0, 0.0))
    ixx, it = 0.08, 12.0
    mp = MassProperties(30.0, 1.5, ixx, it)
    w0 = (6.0, 0.3, -0.2)
    y0 = (0.0,) * 6 + (1.0, 0.0, 0.0, 0.0) + w0
    h, t_end = 0.005, 200.0
    f = lambda t, y: derivative(t, y, earth, lambda t: mp, lambda *a: ZERO, False, None)  # noqa: E731
    y = y0
    worst_norm = 0.0
    n = int(t_end / h)
    for i in range(n):
        y, _ = rk4_step(f, i * h, y, h)
        worst_norm = max(worst_norm, abs(math.sqrt(sum(c * c for c in y[6:10])) - 1.0))
    assert worst_norm < 1e-12
    # RK4 phase error ~ N (lambda h)^5 / 120 = 3e-6 rad over 1192 rad of precession (|lambda h| = 0.03)
    np.testing.assert_allclose(y[10:13], torque_free_state(w0, t_end, ixx, it), rtol=0, atol=1e-5)
    # angular momentum magnitude conserved (inertial frame): |I w| constant in the body
    hmag0 = math.sqrt((ixx * w0[0]) ** 2 + (it * w0[1]) ** 2 + (it * w0[2]) ** 2)
    hmag = math.sqrt((ixx * y[10]) ** 2 + (it * y[11]) ** 2 + (it * y[12]) ** 2)
    assert abs(hmag - hmag0) < 1e-6 * hmag0   # RK4 drift ~ h^4: 2e-7 here


def kepler_position(a, e, mu, t):
    """Position in the orbit plane at time t from periapsis (Kepler's equation, Newton)."""
    n = math.sqrt(mu / a ** 3)
    m = n * t
    ea = m
    for _ in range(50):
        ea -= (ea - e * math.sin(ea) - m) / (1 - e * math.cos(ea))
    return np.array([a * (math.cos(ea) - e), a * math.sqrt(1 - e * e) * math.sin(ea), 0.0])


def test_rk4_convergence_order_on_kepler_orbit():
    earth = Wgs84Earth(omega=0.0, spherical=True)
    mu = 3.986004418e14
    mp = MassProperties(1.0, 0.0, 1.0, 1.0)
    a, e = 7.0e6, 0.1
    rp = a * (1 - e)
    vp = math.sqrt(mu * (1 + e) / rp)
    y0 = (rp, 0.0, 0.0, 0.0, vp, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    t_end = 3000.0
    exact = kepler_position(a, e, mu, t_end)
    errs = []
    for h in (20.0, 10.0, 5.0):
        errs.append(np.linalg.norm(integrate(y0, t_end, h, earth, mp)[:3] - exact))
    orders = [math.log2(errs[i] / errs[i + 1]) for i in range(2)]
    assert all(3.8 < o < 4.2 for o in orders), (errs, orders)


def test_coriolis_deflects_a_dropped_body_east():
    # Free fall from rest at the equator for t s: eastward drift ~ (1/3) omega g t^3 (Coriolis, first order)
    from rocket_core import frames
    earth = Wgs84Earth()
    mp = MassProperties(1.0, 0.0, 1.0, 1.0)
    h0, t = 2000.0, 15.0
    r0 = frames.geodetic_to_ecef(0.0, 0.0, h0)
    y0 = tuple(r0) + (0.0, 0.0, 0.0) + (1.0, 0.0, 0.0, 0.0) + (0.0, 0.0, earth.omega)
    y = integrate(y0, t, 0.01, earth, mp)
    g = np.linalg.norm(np.array(earth.gravitation(r0)) + earth.omega ** 2 * np.array([r0[0], r0[1], 0.0]))
    east = y[1]   # at lon 0 the ECEF y axis is east
    expected = earth.omega * g * t ** 3 / 3.0
    assert abs(east - expected) < 0.02 * expected


def test_a_rate_damped_into_the_subnormal_range_becomes_a_signed_zero_and_nothing_else_moves():
    """A body rate under pure damping (dp/dt = -lambda p) decays geometrically; RK4 would carry it into the
    subnormal doubles (below 2.2e-308), where Intel CPUs take a microcode assist per operation. The RK4 update
    sets such a rate to a zero of its sign, and leaves every normal number exactly as RK4 gives it. Why the
    flight does not change: a subnormal beside a normal double of magnitude 2^-969 or more vanishes in the
    rounding (IEEE 754: that double's ulp is far larger), so adding it or its zero gives the same bits."""
    import sys
    from rocket_dynamics.rigid_body import flush_subnormal, rk4_combine
    tiny = sys.float_info.min
    assert flush_subnormal(5e-324) == 0.0 and math.copysign(1.0, flush_subnormal(-5e-324)) == -1.0
    assert flush_subnormal(tiny) == tiny and flush_subnormal(-tiny) == -tiny and flush_subnormal(1.5) == 1.5
    assert math.copysign(1.0, flush_subnormal(-0.0)) == -1.0
    lam, h = 50.0, 0.005
    x = lam * h
    growth = 1 - x + x ** 2 / 2 - x ** 3 / 6 + x ** 4 / 24      # RK4's factor per step on dp/dt = -lambda p
    y = (0.0,) * 6 + (1.0, 0.0, 0.0, 0.0) + (-1.0, 0.0, 0.0)

    def k(s):
        return (0.0,) * 10 + (-lam * s[10], 0.0, 0.0)
    flushed_at = None
    for n in range(1, 4001):
        k1 = k(y)
        k2 = k(tuple(a + 0.5 * h * b for a, b in zip(y, k1)))
        k3 = k(tuple(a + 0.5 * h * b for a, b in zip(y, k2)))
        k4 = k(tuple(a + h * b for a, b in zip(y, k3)))
        plain = y[10] + h / 6.0 * (k1[10] + k4[10]) + h / 3.0 * (k2[10] + k3[10])
        y = rk4_combine(y, k1, k2, k3, k4, h)
        p = y[10]
        assert p == 0.0 or abs(p) >= tiny                          # never subnormal
        if flushed_at is None and abs(plain) >= tiny:
            assert p == plain                                      # a normal rate: RK4's own bits
            assert p == approx(-growth ** n, rel=1e-9)
        elif flushed_at is None:
            assert p == 0.0 and math.copysign(1.0, p) == -1.0      # flushed, its sign kept
            flushed_at = n
        else:
            assert p == 0.0                                        # and zero stays zero
    assert flushed_at is not None and abs(-growth ** flushed_at) < tiny
    for v in (1.0, -3.7e5, 2.0 ** -969, 6.4e-12):
        for sub in (5e-324, -4.9e-320, 2.2e-308):
            assert v + sub == v
