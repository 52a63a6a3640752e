"""U.S. Standard Atmosphere 1976 above 86 km: kinetic temperature and the number densities of
N2, O, O2, Ar, He and H integrated from 86 km to 1000 km (NOAA-S/T 76-1562, Part 1,
eqs 33 to 45: diffusion with eddy mixing below 115 km, thermal diffusion, the vertical
flux terms of O, O2, Ar and He, and the escape flux of H above 150 km).

The integrals are evaluated once, vectorised, on a 10 m grid with the trapezoid rule, in
the order the dependencies allow (N2; then O and O2, whose diffusion coefficients depend on
N2; then Ar and He on N2 + O + O2; then H on all of them). Pressure P = N k T and density
rho = sum(n_i M_i) / N_A follow; lookups interpolate log P and log rho linearly on the grid.
Checked against the standard's Table I at 100 to 1000 km (tests: within 2 %).
Above 1000 km P and rho continue with the local scale height at 1000 km and T = T(1000 km),
a documented extension.
"""
from __future__ import annotations

import math

import numpy as np

K_BOLTZ = 1.380622e-23       # N m / K
N_AVO = 6.022169e26          # 1 / kmol
R_STAR = 8314.32             # N m / (kmol K)
M0 = 28.9644                 # kg / kmol
G0 = 9.80665
R0 = 6356766.0
SPECIES = ("N2", "O", "O2", "Ar", "He", "H")
MOL = {"N2": 28.0134, "O": 15.9994, "O2": 31.9988, "Ar": 39.948, "He": 4.0026, "H": 1.00797}
N86 = {"N2": 1.129794e20, "O": 8.6e16, "O2": 3.030898e19, "Ar": 1.3514e18, "He": 7.58173e14}   # 1/m^3
N_H_500 = 8.0e10             # 1/m^3 at 500 km
ALPHA = {"He": -0.40, "H": -0.25}          # thermal-diffusion coefficients (others 0)
DIFF_A = {"O": 6.986e20, "O2": 4.863e20, "Ar": 4.487e20, "He": 1.700e21, "H": 3.305e21}   # 1/(m s)
DIFF_B = {"O": 0.750, "O2": 0.750, "Ar": 0.870, "He": 0.691, "H": 0.500}
FLUX_Q = {"O": -5.809644e-13, "O2": 1.366212e-13, "Ar": 9.434079e-14, "He": -2.457369e-13}  # 1/m^3
FLUX_U = {"O": 56903.11, "O2": 86000.0, "Ar": 86000.0, "He": 86000.0}                      # m
FLUX_W = {"O": 2.706240e-14, "O2": 8.333333e-14, "Ar": 8.333333e-14, "He": 6.666667e-13}   # 1/m^3
Q_O, U_O, W_O = -3.416248e-12, 97000.0, 5.008765e-13
PHI_H = 7.2e11               # 1/(m^2 s), vertical flux of H
Z86, Z100, Z115, Z150, Z500, Z1000 = 86000.0, 100000.0, 115000.0, 150000.0, 500000.0, 1000000.0
T7 = 186.8673
STEP_M = 10.0


def temperature(z):
    """Kinetic temperature [K] and its gradient [K/m] for 86 km <= z (arrays)."""
    z = np.asarray(z, dtype=float)
    t = np.full_like(z, T7)
    dt = np.zeros_like(z)
    s2 = (z >= 91000.0) & (z < 110000.0)
    b = (z[s2] - 91000.0) / 19942.9
    root = np.sqrt(1.0 - b * b)
    t[s2] = 263.1905 - 76.3232 * root
    dt[s2] = 76.3232 * b / (19942.9 * root)
    s3 = (z >= 110000.0) & (z < 120000.0)
    t[s3] = 240.0 + 0.012 * (z[s3] - 110000.0)
    dt[s3] = 0.012
    s4 = z >= 120000.0
    xi = (z[s4] - 120000.0) * (R0 + 120000.0) / (R0 + z[s4])
    e = (1000.0 - 360.0) * np.exp(-1.875e-5 * xi)
    t[s4] = 1000.0 - e
    dt[s4] = 1.875e-5 * ((R0 + 120000.0) / (R0 + z[s4])) ** 2 * e
    return t, dt


def eddy_diffusion(z):
    """Eddy-diffusion coefficient K [m^2/s]."""
    z = np.asarray(z, dtype=float)
    k = np.where(z < 95000.0, 120.0, 0.0)
    s = (z >= 95000.0) & (z < Z115)
    a = 4.0e8
    k[s] = 120.0 * np.exp(1.0 - a / (a - (z[s] - 95000.0) ** 2))
    return k


def _flux(z, gas):
    d = z - FLUX_U[gas]
    out = FLUX_Q[gas] * d * d * np.exp(-FLUX_W[gas] * d ** 3)
    if gas == "O":
        below = z < U_O
        e = U_O - z[below]
        out[below] += Q_O * e * e * np.exp(-W_O * e ** 3)
    return out


def _cumint(f, dz):
    out = np.empty_like(f)
    out[0] = 0.0
    out[1:] = np.cumsum(0.5 * (f[1:] + f[:-1]) * dz)
    return out


def build_table(step_m: float = STEP_M):
    """Grid z [m] and arrays T, P, rho, mean molecular weight, and the number densities."""
    z = np.arange(Z86, Z1000 + 0.5 * step_m, step_m)
    t, dtdz = temperature(z)
    g = G0 * (R0 / (R0 + z)) ** 2
    kk = eddy_diffusion(z)
    n = {}
    m_n2 = np.where(z < Z100, M0, MOL["N2"])
    n["N2"] = N86["N2"] * T7 / t * np.exp(-_cumint(m_n2 * g / (R_STAR * t), step_m))

    def diffusing(gas, heavier):
        total = sum(n[s] for s in heavier)
        mean_m = np.where(z < Z100, M0, sum(n[s] * MOL[s] for s in heavier) / total)
        d = DIFF_A[gas] * (t / 273.15) ** DIFF_B[gas] / total
        alpha = ALPHA.get(gas, 0.0)
        thermal = alpha * R_STAR * dtdz / g
        mixed = d * (MOL[gas] + mean_m * kk / d + thermal) / (d + kk)
        f = np.where(z < Z115, mixed, MOL[gas] + thermal) * g / (R_STAR * t) + _flux(z, gas)
        return N86[gas] * T7 / t * np.exp(-_cumint(f, step_m))

    for gas in ("O", "O2"):
        n[gas] = diffusing(gas, ("N2",))
    for gas in ("Ar", "He"):
        n[gas] = diffusing(gas, ("N2", "O", "O2"))
    # hydrogen: zero below 150 km; flux-limited diffusion from 150 to 500 km; diffusive above
    total = n["N2"] + n["O"] + n["O2"] + n["Ar"] + n["He"]
    d_h = DIFF_A["H"] * (t / 273.15) ** DIFF_B["H"] / total
    h_grid = z >= Z150
    tau = np.zeros_like(z)
    tau[h_grid] = _cumint((g * MOL["H"] / (R_STAR * t))[h_grid], step_m)
    i500 = int(round((Z500 - Z86) / step_m))
    t500, tau500 = t[i500], tau[i500]
    integrand = np.where(h_grid & (z < Z500),
                         PHI_H / d_h * (t / t500) ** (1.0 + ALPHA["H"]) * np.exp(tau - tau500), 0.0)
    i150 = int(round((Z150 - Z86) / step_m))
    cum = np.zeros_like(z)
    cum[i150:] = _cumint(integrand[i150:], step_m)
    h_total = cum[i500]
    n["H"] = np.where(h_grid, (N_H_500 + h_total - cum) * (t500 / t) ** (1.0 + ALPHA["H"]) * np.exp(tau500 - tau),
                      0.0)
    ntot = sum(n[s] for s in SPECIES)
    mass = sum(n[s] * MOL[s] for s in SPECIES)
    p = ntot * K_BOLTZ * t
    rho = mass / N_AVO
    return z, t, p, rho, mass / ntot, n


class UpperAtmosphere:
    """Lookups into the integrated 86 to 1000 km profile (built once, about 0.1 s)."""

    def __init__(self, step_m: float = STEP_M):
        self.z, self.t, p, rho, self.m, self.n = build_table(step_m)
        self.step = step_m
        self.lp, self.lr = np.log(p), np.log(rho)
        self._lp, self._lr, self._m = self.lp.tolist(), self.lr.tolist(), self.m.tolist()
        # scale heights at the top for the extension above 1000 km
        self.hp_top = -self.step / (self._lp[-1] - self._lp[-2])
        self.hr_top = -self.step / (self._lr[-1] - self._lr[-2])

    def at(self, z: float):
        """(T [K], P [Pa], rho [kg/m^3], mean molecular weight [kg/kmol]) at geometric z >= 86 km."""
        if z < Z86:
            raise ValueError(f"upper atmosphere starts at 86 km, got {z} m")
        if z >= Z1000:
            t = float(self.t[-1])
            dz = z - Z1000
            return t, math.exp(self._lp[-1] - dz / self.hp_top), math.exp(self._lr[-1] - dz / self.hr_top), self._m[-1]
        x = (z - Z86) / self.step
        i = min(int(x), len(self._lp) - 2)
        f = x - i
        t = float(temperature(np.array([z]))[0][0])
        lp = self._lp[i] + f * (self._lp[i + 1] - self._lp[i])
        lr = self._lr[i] + f * (self._lr[i + 1] - self._lr[i])
        return t, math.exp(lp), math.exp(lr), self._m[i] + f * (self._m[i + 1] - self._m[i])


_UPPER = None


def upper() -> UpperAtmosphere:
    """The shared, lazily built upper-atmosphere table."""
    global _UPPER
    if _UPPER is None:
        _UPPER = UpperAtmosphere()
    return _UPPER
