"""MIL-HDBK-310 non-standard atmosphere profiles, interpolated as Simulink's "Non-Standard Day 310".

Profiles: high/low temperature and high/low density, 1 % or 10 % frequency of occurrence,
with the extreme at 5, 10, 20, 30 or 40 km (physics-notes 4.1). Between the 2 km table rows
the temperature is interpolated linearly and the density logarithmically; pressure and
speed of sound follow from the perfect-gas relation (R = 287.05287 J/(kg K), gamma = 1.4),
viscosity from Sutherland's law. Values are held below 0 m and above 80 km geometric, as
the Simulink block does. The Simulink block takes geopotential altitude and converts it
with R_earth = 6371010 m (``geopotential_to_geometric``); :meth:`at` takes geometric altitude.
"""
from __future__ import annotations

import csv
import math
from pathlib import Path

from rocket_core.interp import search
from rocket_core.jit import kernel

from .atmosphere import GAMMA, R0, SUTHERLAND_BETA, SUTHERLAND_S, AtmosphereState

DATA = Path(__file__).resolve().parent / "data" / "mil_hdbk_310"
R_SIMULINK = 287.05287
R_EARTH_310 = 6371010.0
EXTREMES = {"high_temperature": "HT", "low_temperature": "LT", "high_density": "HD", "low_density": "LD"}
EXTREME_ALTITUDES_KM = (5, 10, 20, 30, 40)
FREQUENCIES_PERCENT = (1, 10)


def geopotential_to_geometric(h: float) -> float:
    """Simulink's conversion of a geopotential altitude [m] to geometric [m]."""
    return h * R_EARTH_310 / (R_EARTH_310 - h)


class MilHdbk310:
    """One MIL-HDBK-310 profile.

    Parameters
    ----------
    extreme : 'high_temperature', 'low_temperature', 'high_density' or 'low_density'
    frequency_percent : 1 or 10
    extreme_altitude_km : 5, 10, 20, 30 or 40
    """

    def __init__(self, extreme: str, frequency_percent: int, extreme_altitude_km: int):
        if extreme not in EXTREMES:
            raise ValueError(f"MIL-HDBK-310 extreme {extreme!r}: accepted {sorted(EXTREMES)}")
        if frequency_percent not in FREQUENCIES_PERCENT:
            raise ValueError(f"MIL-HDBK-310 frequency {frequency_percent}%: accepted 1 or 10")
        if extreme_altitude_km not in EXTREME_ALTITUDES_KM:
            raise ValueError(f"MIL-HDBK-310 extreme altitude {extreme_altitude_km} km: accepted {EXTREME_ALTITUDES_KM}")
        code = EXTREMES[extreme]
        path = DATA / f"{code}{extreme_altitude_km}.csv"
        rows = list(csv.reader(path.open()))[1:]
        z, t, rho = [], [], []
        for r in rows:
            vals = [float(v) for v in r]
            if code in ("HT", "LT"):
                tt, rr = (vals[1], vals[2]) if frequency_percent == 1 else (vals[3], vals[4])
            else:
                rr, tt = (vals[1], vals[2]) if frequency_percent == 1 else (vals[3], vals[4])
            z.append(vals[0] * 1000.0)
            t.append(tt)
            rho.append(rr)
        self.z, self.t, self.log_rho = tuple(z), tuple(t), tuple(math.log(v) for v in rho)
        self.name = f"MIL-HDBK-310 {extreme.replace('_', ' ')} {frequency_percent}% at {extreme_altitude_km} km"

    def at(self, z: float) -> AtmosphereState:
        """Atmosphere at geometric altitude z [m] (held outside 0 to 80 km)."""
        return AtmosphereState(*mil310_at(z, self.z, self.t, self.log_rho))


@kernel
def mil310_at(z, zs, ts, log_rhos) -> tuple:
    """(T, p, rho, a, mu, geopotential height) of a MIL-HDBK-310 profile (z, T, ln rho) at z [m]."""
    n = len(zs)
    zz = min(max(z, zs[0]), zs[n - 1])
    i = min(search(zs, zz), n - 2)
    f = (zz - zs[i]) / (zs[i + 1] - zs[i])
    t = ts[i] + f * (ts[i + 1] - ts[i])
    rho = math.exp(log_rhos[i] + f * (log_rhos[i + 1] - log_rhos[i]))
    p = rho * R_SIMULINK * t
    a = math.sqrt(GAMMA * R_SIMULINK * t)
    mu = SUTHERLAND_BETA * t ** 1.5 / (t + SUTHERLAND_S)
    return t, p, rho, a, mu, R0 * z / (R0 + z)
