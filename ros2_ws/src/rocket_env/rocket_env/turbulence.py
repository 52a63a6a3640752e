"""Continuous von Karman turbulence (paper eqs 10 to 15) with MIL-HDBK-1797 scales and intensities.

Forming filters (MIL-HDBK-1797 rational approximations, physics-notes 1.3) driven by unit
white noise of one-sided PSD 1 (samples of variance pi / dt):

    Hu(s) = su sqrt(2 Lu / (pi V)) (1 + 0.25 Tu s) / (1 + 1.357 Tu s + 0.1987 Tu^2 s^2),     Tu = Lu / V
    Hv(s) = sv sqrt(2 Lv / (pi V)) (1 + 2.7478 Tv s + 0.3398 Tv^2 s^2)
                                   / (1 + 2.9958 Tv s + 1.9754 Tv^2 s^2 + 0.1539 Tv^3 s^3),    Tv = 2 Lv / V
    Hw(s) = Hv with sw, Lw
    Hp(s) = sw sqrt(0.8 / V) (pi / (4 b))^(1/6) / ((2 Lw)^(1/3) (1 + 4 b / (pi V) s))
    Hq(s) = (s / V) / (1 + 4 b / (pi V) s) * Hw(s),   Hr(s) = (s / V) / (1 + 3 b / (pi V) s) * Hv(s)

Their spectra are eqs 10 to 15 with the MIL-F-8785C scale lengths L_v,w = 2 L_v,w(1797);
the paper's choice of positive signs for q and r is kept. Each filter is discretised by the
bilinear (Tustin) transform at the exchange step and run in transposed direct form II; the
coefficients follow V and L step by step while the filter state carries over. The gains are
normalised so that the variance is exactly sigma^2 (the rational fits alone give 0.968 and
0.957 sigma^2 for u and v, physics-notes 1.3).

Scale lengths and intensities (MIL-HDBK-1797, h in ft): below 1000 ft Lu = h / (0.177 +
0.000823 h)^1.2, Lv = Lu / 2, Lw = h / 2, sigma_w = 0.1 W20, sigma_u,v = sigma_w / (0.177 +
0.000823 h)^0.4; above 2000 ft Lu = 2500 ft, Lv = Lw = 1250 ft and sigma from the
probability-of-exceedance table (MIL-F-8785C Fig. 7, physics-notes 1.5); linear blend between.
h is clipped at 10 ft. The span b (rates only): the fin tip-to-tip span, see the README.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocket_core.interp import interp_hold
from rocket_core.jit import kernel

FT = 0.3048
# probability of exceedance -> sigma [ft/s] at altitudes [ft] (physics-notes 1.5)
SIGMA_ALT_FT = (500.0, 1750.0, 3750.0, 7500.0, 15000.0, 25000.0, 35000.0, 45000.0, 55000.0, 65000.0, 75000.0,
                80000.0)
SIGMA_TABLE_FTPS = {
    2e-1: (3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    1e-1: (4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    1e-2: (6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0),
    1e-3: (8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0),
    1e-4: (11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1),
    1e-5: (15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1),
    1e-6: (18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2),
}
V_MIN = 5.0   # m/s: the frozen-field filters need a positive airspeed (on the pad V = 0)


def high_altitude_sigma(h_ft: float, p_exceed: float) -> float:
    """sigma [ft/s] of the medium/high-altitude table, linear in altitude, held past its ends."""
    return interp_hold(SIGMA_ALT_FT, SIGMA_TABLE_FTPS[p_exceed], h_ft)


def scales(h_m: float, w20_mps: float, p_exceed: float):
    """((Lu, Lv, Lw) [m], (su, sv, sw) [m/s]) at height h above ground (MIL-HDBK-1797)."""
    return turbulence_scales(h_m, w20_mps, SIGMA_TABLE_FTPS[p_exceed])


@kernel
def turbulence_scales(h_m, w20_mps, sigma_row_ftps):
    """((Lu, Lv, Lw) [m], (su, sv, sw) [m/s]) at height h above ground for one row of the
    probability-of-exceedance table (MIL-HDBK-1797): low-altitude below 1000 ft, the table above
    2000 ft, linear between."""
    h = max(h_m / FT, 10.0)
    hl = min(h, 1000.0)
    k = 0.177 + 0.000823 * hl
    lu_low = hl / k ** 1.2
    sw_low = 0.1 * w20_mps / FT
    su_low = sw_low / k ** 0.4
    s_high = interp_hold(SIGMA_ALT_FT, sigma_row_ftps, max(h, 2000.0))
    if h <= 1000.0:
        lu, lv, lw, su, sv, sw = lu_low, lu_low / 2.0, hl / 2.0, su_low, su_low, sw_low
    elif h >= 2000.0:
        lu, lv, lw, su, sv, sw = 2500.0, 1250.0, 1250.0, s_high, s_high, s_high
    else:
        f = (h - 1000.0) / 1000.0
        lu = lu_low + f * (2500.0 - lu_low)
        lv = lu_low / 2.0 + f * (1250.0 - lu_low / 2.0)
        lw = hl / 2.0 + f * (1250.0 - hl / 2.0)
        su = su_low + f * (s_high - su_low)
        sv = su
        sw = sw_low + f * (s_high - sw_low)
    return (lu * FT, lv * FT, lw * FT), (su * FT, sv * FT, sw * FT)


# ------------------------------------------------------------------ spectra (one-sided, omega in rad/s)
def psd_u(omega, sigma, lu, v):
    """Eq. 10."""
    x = 1.339 * lu * np.asarray(omega) / v
    return 2.0 * sigma ** 2 * lu / (math.pi * v) / (1.0 + x * x) ** (5.0 / 6.0)


def psd_vw(omega, sigma, l1797, v):
    """Eqs 12 and 14 with the MIL-F-8785C length 2 L(1797)."""
    lc = 2.0 * l1797
    x = 1.339 * lc * np.asarray(omega) / v
    return sigma ** 2 * lc / (math.pi * v) * (1.0 + 8.0 / 3.0 * x * x) / (1.0 + x * x) ** (11.0 / 6.0)


# ------------------------------------------------------------------ filters in the variable T = L / V
def _tf_u(t):
    return (1.0, 0.25 * t), (1.0, 1.357 * t, 0.1987 * t * t)


def _tf_vw(t):
    return (1.0, 2.7478 * t, 0.3398 * t * t), (1.0, 2.9958 * t, 1.9754 * t * t, 0.1539 * t ** 3)


def _variance_ratio(tf, time_per_length: float) -> float:
    """Fraction of sigma^2 that the rational fit carries: integral_0^inf |H(jw)|^2 dw / sigma^2.

    With |H|^2 = sigma^2 (2 L / (pi V)) |N(jwT)/D(jwT)|^2 and T = time_per_length * L / V this is
    2 / (pi time_per_length) * integral_0^inf |N(jx)/D(jx)|^2 dx.
    """
    from scipy.integrate import quad
    num, den = tf(1.0)

    def mag2(w):
        s = 1j * w
        return abs(np.polyval(num[::-1], s) / np.polyval(den[::-1], s)) ** 2
    total = quad(mag2, 0.0, np.inf, limit=400)[0]
    return total * 2.0 / (math.pi * time_per_length)


# |H|^2 = sigma^2 (2 L / (pi V)) |N/D|^2 integrates to sigma^2 * ratio; the gains that make it sigma^2,
# 1 / sqrt(_variance_ratio(_tf_u, 1.0)) (Tu = Lu / V) and 1 / sqrt(_variance_ratio(_tf_vw, 2.0))
# (Tv = 2 Lv / V), as scipy.integrate.quad gives them (test_turbulence recomputes them): written as numbers
# so that importing the environment does not import scipy.integrate (0.7 s of every node start)
GAIN_FIX_U = 1.0160200330228868
GAIN_FIX_VW = 1.0193812789491408


@kernel
def tustin1(n0, n1, d0, d1, dt):
    """Bilinear transform of (n0 + n1 s) / (d0 + d1 s) -> (b, a) in z^-1 with a[0] = 1."""
    k = 2.0 / dt
    nk1, dk1 = n1 * k, d1 * k
    a0 = d0 + dk1
    return ((n0 + nk1) / a0, (n0 - nk1) / a0), (1.0, (d0 - dk1) / a0)


@kernel
def tustin2(n0, n1, n2, d0, d1, d2, dt):
    """Bilinear transform of a second-order N(s) / D(s) (ascending powers)."""
    k = 2.0 / dt
    nk1, nk2, dk1, dk2 = n1 * k, n2 * k * k, d1 * k, d2 * k * k
    a0 = d0 + dk1 + dk2
    return (((n0 + nk1 + nk2) / a0, (2.0 * n0 - 2.0 * nk2) / a0, (n0 - nk1 + nk2) / a0),
            (1.0, (2.0 * d0 - 2.0 * dk2) / a0, (d0 - dk1 + dk2) / a0))


@kernel
def tustin3(n0, n1, n2, n3, d0, d1, d2, d3, dt):
    """Bilinear transform of a third-order N(s) / D(s) (ascending powers)."""
    k = 2.0 / dt
    nk1, nk2, nk3 = n1 * k, n2 * k * k, n3 * k * k * k
    dk1, dk2, dk3 = d1 * k, d2 * k * k, d3 * k * k * k
    a0 = d0 + dk1 + dk2 + dk3
    return (((n0 + nk1 + nk2 + nk3) / a0, (3.0 * n0 + nk1 - nk2 - 3.0 * nk3) / a0,
             (3.0 * n0 - nk1 - nk2 + 3.0 * nk3) / a0, (n0 - nk1 + nk2 - nk3) / a0),
            (1.0, (3.0 * d0 + dk1 - dk2 - 3.0 * dk3) / a0, (3.0 * d0 - dk1 - dk2 + 3.0 * dk3) / a0,
             (d0 - dk1 + dk2 - dk3) / a0))


@kernel
def filter_coefficients(lengths, sig, v, span, dt):
    """Discrete (b, a) of the u, v, w, p, q, r forming filters at airspeed v (Tustin at dt)."""
    lu, lv, lw = lengths
    su, sv, sw = sig
    tu = lu / v
    bu, au = tustin2(1.0, 0.25 * tu, 0.0, 1.0, 1.357 * tu, 0.1987 * tu * tu, dt)
    gu = su * math.sqrt(2.0 * lu / (math.pi * v)) * GAIN_FIX_U
    tv = 2.0 * lv / v
    bv, av = tustin3(1.0, 2.7478 * tv, 0.3398 * tv * tv, 0.0, 1.0, 2.9958 * tv, 1.9754 * tv * tv,
                     0.1539 * tv ** 3, dt)
    gv = sv * math.sqrt(2.0 * lv / (math.pi * v)) * GAIN_FIX_VW
    tw = 2.0 * lw / v
    bw, aw = tustin3(1.0, 2.7478 * tw, 0.3398 * tw * tw, 0.0, 1.0, 2.9958 * tw, 1.9754 * tw * tw,
                     0.1539 * tw ** 3, dt)
    gw = sw * math.sqrt(2.0 * lw / (math.pi * v)) * GAIN_FIX_VW
    tp = 4.0 * span / (math.pi * v)
    bp, ap = tustin1(1.0, 0.0, 1.0, tp, dt)
    gp = sw * math.sqrt(0.8 / v) * (math.pi / (4.0 * span)) ** (1.0 / 6.0) / (2.0 * lw) ** (1.0 / 3.0)
    bq, aq = tustin1(0.0, 1.0 / v, 1.0, tp, dt)
    br, ar = tustin1(0.0, 1.0 / v, 1.0, 3.0 * span / (math.pi * v), dt)
    return (((bu[0] * gu, bu[1] * gu, bu[2] * gu), au),
            ((bv[0] * gv, bv[1] * gv, bv[2] * gv, bv[3] * gv), av),
            ((bw[0] * gw, bw[1] * gw, bw[2] * gw, bw[3] * gw), aw),
            ((bp[0] * gp, bp[1] * gp), ap), (bq, aq), (br, ar))


@kernel
def von_karman_step(z, height_agl_m, airspeed_mps, w20_mps, sigma_row_ftps, intensity, span, rates, dt, noise):
    """One exchange step of the forming filters (transposed direct form II, explicit state).

    z: the 11 filter states (u 2, v 3, w 3, p, q, r); noise: 4 unit white-noise samples already scaled
    by sqrt(pi / dt); intensity multiplies every sigma. Returns ((u, v, w) [m/s], (p, q, r) [rad/s],
    sigmas, lengths, new z)."""
    v = max(airspeed_mps, V_MIN)
    lengths, s0 = turbulence_scales(height_agl_m, w20_mps, sigma_row_ftps)
    sig = (s0[0] * intensity, s0[1] * intensity, s0[2] * intensity)
    (bu, au), (bv, av), (bw, aw), (bp, ap), (bq, aq), (br, ar) = filter_coefficients(lengths, sig, v, span, dt)
    x = noise[0]
    u = bu[0] * x + z[0]
    zu0 = bu[1] * x - au[1] * u + z[1]
    zu1 = bu[2] * x - au[2] * u
    x = noise[1]
    vv = bv[0] * x + z[2]
    zv0 = bv[1] * x - av[1] * vv + z[3]
    zv1 = bv[2] * x - av[2] * vv + z[4]
    zv2 = bv[3] * x - av[3] * vv
    x = noise[2]
    w = bw[0] * x + z[5]
    zw0 = bw[1] * x - aw[1] * w + z[6]
    zw1 = bw[2] * x - aw[2] * w + z[7]
    zw2 = bw[3] * x - aw[3] * w
    zp, zq, zr = z[8], z[9], z[10]
    p = q = r = 0.0
    if rates:
        x = noise[3]
        p = bp[0] * x + zp
        zp = bp[1] * x - ap[1] * p
        q = bq[0] * w + zq
        zq = bq[1] * w - aq[1] * q
        r = br[0] * vv + zr
        zr = br[1] * vv - ar[1] * r
    return (u, vv, w), (p, q, r), sig, lengths, (zu0, zu1, zv0, zv1, zv2, zw0, zw1, zw2, zp, zq, zr)


@dataclass(frozen=True)
class TurbulenceSample:
    velocity_body: tuple     # u, v, w [m/s]
    rates_body: tuple        # p, q, r [rad/s]
    sigma: tuple             # su, sv, sw [m/s]
    lengths: tuple           # Lu, Lv, Lw [m] (MIL-HDBK-1797)


ZERO_STATE = (0.0,) * 11


class VonKarman:
    """Von Karman turbulence generator (frozen parameters), stepped once per exchange step.

    The filters' state (``ZERO_STATE`` at the start) and the noise stream are the caller's: ``step``
    takes them and returns the new filter state, so the generator itself never changes.

    Parameters
    ----------
    dt : float, exchange step [s]
    w20_mps : float, wind speed at 20 ft (low-altitude intensity)
    p_exceed : float, probability of exceedance (medium/high-altitude intensity)
    span_m : float, span b for the angular rates
    rates : bool, generate p, q, r
    intensity : float, multiplies every sigma (1: the tables' values)
    """

    def __init__(self, dt, w20_mps, p_exceed, span_m, rates, intensity=1.0):
        if p_exceed not in SIGMA_TABLE_FTPS:
            raise ValueError(f"probability of exceedance {p_exceed}: accepted {sorted(SIGMA_TABLE_FTPS)}")
        self.dt, self.w20, self.pe, self.b, self.rates = dt, w20_mps, p_exceed, span_m, rates
        self.intensity = intensity
        self.row = SIGMA_TABLE_FTPS[p_exceed]
        self.noise_scale = math.sqrt(math.pi / dt)

    def kernel_params(self) -> tuple:
        """(W20, sigma table row, intensity, span, rates, dt) of :func:`von_karman_step`."""
        return self.w20, self.row, self.intensity, self.b, self.rates, self.dt

    def coefficients(self, lengths, sig, v):
        """Discrete (b, a) of the u, v, w, p, q, r filters at airspeed v."""
        return dict(zip("uvwpqr", filter_coefficients(lengths, sig, v, self.b, self.dt)))

    def step(self, z: tuple, rng, height_agl_m: float, airspeed_mps: float) -> tuple:
        """(new filter state, TurbulenceSample): one sample of body-axis turbulence from filter state z,
        drawing 4 normal numbers from rng in a fixed order."""
        n = rng.standard_normal(4) * self.noise_scale
        vel, rates, sig, lengths, z = von_karman_step(
            z, height_agl_m, airspeed_mps, self.w20, self.row, self.intensity, self.b, self.rates, self.dt,
            (float(n[0]), float(n[1]), float(n[2]), float(n[3])))
        return z, TurbulenceSample(vel, rates, sig, lengths)
