"""U.S. Standard Atmosphere 1976 from -5 km to 1000 km geometric.

Constants and layers from NOAA-S/T 76-1562 (physics-notes 3.1): the layer model to 86 km
(molecular-scale temperature, hydrostatic pressure) and above 86 km the standard's upper
model (``upper_atmosphere``: kinetic temperature, six species' number densities). Above
1000 km pressure and density continue with the 1000 km scale height (documented extension);
below -5 km a ``ValueError`` is raised; never NaN. Hand-written scalar code for the per-step
call (ambiance is ~100x slower per scalar call and stops at 81 km, physics-notes 3.3);
``us76_array`` vectorises it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocket_core.jit import kernel

R_STAR = 8314.32          # N m / (kmol K)
M0 = 28.9644              # kg / kmol
G0 = 9.80665              # m / s^2
R0 = 6356766.0            # m, effective Earth radius for geopotential height
GAMMA = 1.40
R_AIR = R_STAR / M0       # 287.053 J / (kg K)
GMR = G0 * M0 / R_STAR    # 0.034163194736310 K / m
SUTHERLAND_BETA = 1.458e-6
SUTHERLAND_S = 110.4
Z_MIN = -5000.0
Z_MAX_LAYERS = 86000.0

# base geopotential height [m'], lapse rate [K/m'], base temperature [K]
_H = (0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0)
_L = (-0.0065, 0.0, 0.0010, 0.0028, 0.0, -0.0028, -0.0020)
_T = [288.15]
_P = [101325.0]
for _i in range(7):
    _dh = _H[_i + 1] - _H[_i]
    _t1 = _T[_i] + _L[_i] * _dh
    if _L[_i] == 0.0:
        _p1 = _P[_i] * math.exp(-GMR * _dh / _T[_i])
    else:
        _p1 = _P[_i] * (_T[_i] / _t1) ** (GMR / _L[_i])
    _T.append(_t1)
    _P.append(_p1)
_T = tuple(_T)
_P = tuple(_P)


@dataclass(frozen=True)
class AtmosphereState:
    temperature: float      # K
    pressure: float         # Pa
    density: float          # kg/m^3
    speed_of_sound: float   # m/s
    viscosity: float        # Pa s
    geopotential_altitude: float  # m'


def geopotential(z: float) -> float:
    """Geopotential height [m'] of geometric altitude z [m]."""
    return R0 * z / (R0 + z)


def us76(z: float) -> AtmosphereState:
    """US76 at geometric altitude z [m], z >= -5000 (the upper model above 86 km)."""
    if not (z >= Z_MIN):
        raise ValueError(f"US76: altitude {z!r} m is below the model's lower limit {Z_MIN} m")
    h = geopotential(z)
    if z > Z_MAX_LAYERS:
        from .upper_atmosphere import upper
        t, p, rho, m = upper().at(z)
        a = math.sqrt(GAMMA * R_STAR / m * t)
        mu = SUTHERLAND_BETA * t ** 1.5 / (t + SUTHERLAND_S)   # Sutherland extrapolated: indicative only
        return AtmosphereState(t, p, rho, a, mu, h)
    return AtmosphereState(*us76_layers(z))


@kernel
def us76_layers(z: float) -> tuple:
    """(T, p, rho, a, mu, geopotential height) of the layer model at geometric altitude z <= 86 km."""
    h = R0 * z / (R0 + z)
    if h >= _H[7]:
        t = _T[7]
        p = _P[7] * math.exp(-GMR * (h - _H[7]) / t)
    else:
        i = 0
        while i < 6 and h >= _H[i + 1]:
            i += 1
        lb, tb, pb, hb = _L[i], _T[i], _P[i], _H[i]
        t = tb + lb * (h - hb)
        if lb == 0.0:
            p = pb * math.exp(-GMR * (h - hb) / tb)
        else:
            p = pb * (tb / t) ** (GMR / lb)
    rho = p / (R_AIR * t)
    a = math.sqrt(GAMMA * R_AIR * t)
    mu = SUTHERLAND_BETA * t ** 1.5 / (t + SUTHERLAND_S)
    return t, p, rho, a, mu, h


def us76_array(z) -> dict:
    """Vectorised :func:`us76` over an array of altitudes [m] -> dict of arrays (numpy, no loop)."""
    z = np.asarray(z, dtype=float)
    if np.any(~(z >= Z_MIN)):
        raise ValueError(f"US76: altitudes below the model's lower limit {Z_MIN} m (or NaN) in the input")
    h = R0 * z / (R0 + z)
    lo = z <= Z_MAX_LAYERS
    hb = np.array(_H)
    i = np.clip(np.searchsorted(hb, h, side="right") - 1, 0, 6)
    lb, tb, pb = np.array(_L)[i], np.array(_T)[i], np.array(_P)[i]
    t = tb + lb * (h - hb[i])
    with np.errstate(divide="ignore", invalid="ignore"):
        p = np.where(lb == 0.0, pb * np.exp(-GMR * (h - hb[i]) / tb), pb * (tb / t) ** (GMR / np.where(lb == 0, 1, lb)))
    m = np.full_like(z, M0)
    if np.any(~lo):
        from .upper_atmosphere import upper
        u = upper()
        zu = np.minimum(z[~lo], u.z[-1])
        t[~lo] = np.interp(zu, u.z, u.t)
        p[~lo] = np.exp(np.interp(zu, u.z, u.lp) - np.maximum(z[~lo] - u.z[-1], 0.0) / u.hp_top)
        m[~lo] = np.interp(zu, u.z, u.m)
    rho = np.where(lo, p / (R_AIR * t), 0.0)
    if np.any(~lo):
        rho[~lo] = np.exp(np.interp(zu, u.z, u.lr) - np.maximum(z[~lo] - u.z[-1], 0.0) / u.hr_top)
    return {"temperature": t, "pressure": p, "density": rho,
            "speed_of_sound": np.sqrt(GAMMA * R_STAR / m * t),
            "viscosity": SUTHERLAND_BETA * t ** 1.5 / (t + SUTHERLAND_S)}
