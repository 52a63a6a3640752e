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

FT = 0.3048
# probability of exceedance -> sigma [ft/s] at altitudes [ft] (physics-notes 1.5)
SIGMA_ALT_FT = (500, 1750, 3750, 7500, 15000, 25000, 35000, 45000, 55000, 65000, 75000, 80000)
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
    return float(np.interp(h_ft, SIGMA_ALT_FT, SIGMA_TABLE_FTPS[p_exceed]))


def scales(h_m: float, w20_mps: float, p_exceed: float):
    """((Lu, Lv, Lw) [m], (su, sv, sw) [m/s]) at height h above ground (MIL-HDBK-1797)."""
    h = max(h_m / FT, 10.0)

    def low(hh):
        k = 0.177 + 0.000823 * hh
        lu = hh / k ** 1.2
        sw = 0.1 * w20_mps / FT
        su = sw / k ** 0.4
        return (lu, lu / 2.0, hh / 2.0), (su, su, sw)

    def high(hh):
        s = high_altitude_sigma(hh, p_exceed)
        return (2500.0, 1250.0, 1250.0), (s, s, s)

    if h <= 1000.0:
        lengths, sig = low(h)
    elif h >= 2000.0:
        lengths, sig = high(h)
    else:
        f = (h - 1000.0) / 1000.0
        (l0, s0), (l1, s1) = low(1000.0), high(2000.0)
        lengths = tuple(a + f * (b - a) for a, b in zip(l0, l1))
        sig = tuple(a + f * (b - a) for a, b in zip(s0, s1))
    return tuple(v * FT for v in lengths), tuple(v * FT for v in sig)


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


# |H|^2 = sigma^2 (2 L / (pi V)) |N/D|^2 integrates to sigma^2 * ratio
GAIN_FIX_U = 1.0 / math.sqrt(_variance_ratio(_tf_u, 1.0))      # Tu = Lu / V
GAIN_FIX_VW = 1.0 / math.sqrt(_variance_ratio(_tf_vw, 2.0))    # Tv = 2 Lv / V


def _binom_matrix(n: int):
    """M[j][i]: coefficient of z^-j in (1 - z^-1)^i (1 + z^-1)^(n - i)."""
    out = [[0.0] * (n + 1) for _ in range(n + 1)]
    for i in range(n + 1):
        p = np.polynomial.polynomial.polymul(np.polynomial.polynomial.polypow([1.0, -1.0], i),
                                             np.polynomial.polynomial.polypow([1.0, 1.0], n - i))
        for j in range(n + 1):
            out[j][i] = float(p[j])
    return out


_M = {n: _binom_matrix(n) for n in (1, 2, 3)}


def bilinear(num, den, dt):
    """Tustin transform of N(s)/D(s) (ascending powers) -> (b, a) in z^-1, a[0] = 1."""
    n = len(den) - 1
    num = tuple(num) + (0.0,) * (n + 1 - len(num))
    k = 2.0 / dt
    nk = [c * k ** i for i, c in enumerate(num)]
    dk = [c * k ** i for i, c in enumerate(den)]
    m = _M[n]
    b = [sum(m[j][i] * nk[i] for i in range(n + 1)) for j in range(n + 1)]
    a = [sum(m[j][i] * dk[i] for i in range(n + 1)) for j in range(n + 1)]
    a0 = a[0]
    return [x / a0 for x in b], [x / a0 for x in a]


class Df2t:
    """Transposed direct form II with coefficients that may change between samples."""

    def __init__(self, order: int):
        self.z = [0.0] * order

    def __call__(self, b, a, x: float) -> float:
        z = self.z
        y = b[0] * x + z[0]
        n = len(z)
        for i in range(n - 1):
            z[i] = b[i + 1] * x - a[i + 1] * y + z[i + 1]
        z[n - 1] = b[n] * x - a[n] * y
        return y


@dataclass(frozen=True)
class TurbulenceSample:
    velocity_body: tuple     # u, v, w [m/s]
    rates_body: tuple        # p, q, r [rad/s]
    sigma: tuple             # su, sv, sw [m/s]
    lengths: tuple           # Lu, Lv, Lw [m] (MIL-HDBK-1797)


class VonKarman:
    """Von Karman turbulence generator, stepped once per exchange step.

    Parameters
    ----------
    dt : float, exchange step [s]
    w20_mps : float, wind speed at 20 ft (low-altitude intensity)
    p_exceed : float, probability of exceedance (medium/high-altitude intensity)
    span_m : float, span b for the angular rates
    rates : bool, generate p, q, r
    rng : numpy Generator
    """

    def __init__(self, dt, w20_mps, p_exceed, span_m, rates, rng):
        if p_exceed not in SIGMA_TABLE_FTPS:
            raise ValueError(f"probability of exceedance {p_exceed}: accepted {sorted(SIGMA_TABLE_FTPS)}")
        self.dt, self.w20, self.pe, self.b, self.rates, self.rng = dt, w20_mps, p_exceed, span_m, rates, rng
        self.f = {k: Df2t(n) for k, n in (("u", 2), ("v", 3), ("w", 3), ("p", 1), ("q", 1), ("r", 1))}
        self.noise_scale = math.sqrt(math.pi / dt)

    def coefficients(self, lengths, sig, v):
        """Discrete (b, a) of the u, v, w, p, q, r filters at airspeed v."""
        lu, lv, lw = lengths
        su, sv, sw = sig
        out = {}
        bu, au = bilinear(*_tf_u(lu / v), self.dt)
        gu = su * math.sqrt(2.0 * lu / (math.pi * v)) * GAIN_FIX_U
        out["u"] = ([c * gu for c in bu], au)
        for key, ll, ss in (("v", lv, sv), ("w", lw, sw)):
            bb, aa = bilinear(*_tf_vw(2.0 * ll / v), self.dt)
            g = ss * math.sqrt(2.0 * ll / (math.pi * v)) * GAIN_FIX_VW
            out[key] = ([c * g for c in bb], aa)
        b = self.b
        tp = 4.0 * b / (math.pi * v)
        bp, ap = bilinear((1.0,), (1.0, tp), self.dt)
        gp = sw * math.sqrt(0.8 / v) * (math.pi / (4.0 * b)) ** (1.0 / 6.0) / (2.0 * lw) ** (1.0 / 3.0)
        out["p"] = ([c * gp for c in bp], ap)
        bq, aq = bilinear((0.0, 1.0 / v), (1.0, tp), self.dt)
        out["q"] = (bq, aq)
        br, ar = bilinear((0.0, 1.0 / v), (1.0, 3.0 * b / (math.pi * v)), self.dt)
        out["r"] = (br, ar)
        return out

    def step(self, height_agl_m: float, airspeed_mps: float) -> TurbulenceSample:
        """One sample of body-axis turbulence (draws 4 normal numbers in a fixed order)."""
        v = max(airspeed_mps, V_MIN)
        lengths, sig = scales(height_agl_m, self.w20, self.pe)
        c = self.coefficients(lengths, sig, v)
        n = self.rng.standard_normal(4) * self.noise_scale
        f = self.f
        u = f["u"](*c["u"], n[0])
        vv = f["v"](*c["v"], n[1])
        w = f["w"](*c["w"], n[2])
        if self.rates:
            p = f["p"](*c["p"], n[3])
            q = f["q"](*c["q"], w)
            r = f["r"](*c["r"], vv)
        else:
            p = q = r = 0.0
        return TurbulenceSample((u, vv, w), (p, q, r), sig, lengths)
