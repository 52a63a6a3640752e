"""Mean wind: none, constant, power-law or logarithmic boundary layer, a table, or a sounding.

Directions follow the meteorological convention: the direction the wind blows FROM,
clockwise from north; the returned vector is the air velocity in NED (where it goes).
Heights are above the launch site. Tables and soundings are interpolated linearly in the
north and east components (no wrap-around at 360 deg) and held beyond their ends.
Boundary layers: power law V = V_ref (h / h_ref)^alpha; logarithmic
V = V_ref ln(h / z0) / ln(h_ref / z0), zero at and below the roughness length z0.
"""
from __future__ import annotations

import bisect
import math


def from_direction_to_ned(speed: float, from_deg: float) -> tuple:
    """Air velocity NED [m/s] of a wind of `speed` blowing from `from_deg`."""
    a = math.radians(from_deg)
    return (-speed * math.cos(a), -speed * math.sin(a), 0.0)


class _Profile:
    """Piecewise-linear N/E wind against height."""

    def __init__(self, heights, speeds, from_deg):
        vec = [from_direction_to_ned(s, d) for s, d in zip(speeds, from_deg)]
        self.h = tuple(heights)
        self.n = tuple(v[0] for v in vec)
        self.e = tuple(v[1] for v in vec)

    def at(self, h: float) -> tuple:
        hs = self.h
        if h <= hs[0]:
            return (self.n[0], self.e[0], 0.0)
        if h >= hs[-1]:
            return (self.n[-1], self.e[-1], 0.0)
        i = bisect.bisect_right(hs, h) - 1
        f = (h - hs[i]) / (hs[i + 1] - hs[i])
        return (self.n[i] + f * (self.n[i + 1] - self.n[i]), self.e[i] + f * (self.e[i + 1] - self.e[i]), 0.0)


class WindModel:
    """Mean wind from the ``environment.wind`` config section (and a sounding, if one is given)."""

    def __init__(self, wind_cfg, sounding=None):
        self.kind = wind_cfg.model
        self.cfg = wind_cfg
        if self.kind == "constant":
            self.const = from_direction_to_ned(wind_cfg.speed_mps, wind_cfg.from_direction_deg)
        elif self.kind == "table":
            self.profile = _Profile(wind_cfg.altitude_m, wind_cfg.speed_table_mps, wind_cfg.from_direction_table_deg)
        elif self.kind == "sounding":
            if sounding is None:
                raise ValueError("wind model 'sounding' needs environment.sounding_file")
            self.profile = _Profile(sounding.height_m, sounding.speed_mps, sounding.from_deg)

    def speed_at(self, h: float) -> float:
        """Mean wind speed [m/s] at height h above the site (boundary-layer models)."""
        c = self.cfg
        if self.kind == "power_law":
            return c.speed_mps * (max(h, 0.0) / c.reference_height_m) ** c.power_law_exponent
        if self.kind == "logarithmic":
            if h <= c.roughness_length_m:
                return 0.0
            return c.speed_mps * math.log(h / c.roughness_length_m) / math.log(c.reference_height_m /
                                                                               c.roughness_length_m)
        n, e, _ = self.at(h)
        return math.hypot(n, e)

    def at(self, height_agl_m: float) -> tuple:
        """Mean wind NED [m/s] at a height above the launch site [m]."""
        k = self.kind
        if k == "none":
            return (0.0, 0.0, 0.0)
        if k == "constant":
            return self.const
        if k in ("power_law", "logarithmic"):
            return from_direction_to_ned(self.speed_at(height_agl_m), self.cfg.from_direction_deg)
        return self.profile.at(height_agl_m)
