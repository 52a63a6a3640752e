"""Mean wind: none, constant, or a table against height above the launch site.

Directions follow the meteorological convention: the direction the wind blows FROM,
clockwise from north. The returned vector is the air velocity in NED (where it goes).
Table rows are interpolated linearly in the north and east components (no wrap-around
problem at 360 deg) and held constant outside the table.
"""
from __future__ import annotations

import bisect
import math


def from_direction_to_ned(speed: float, from_deg: float) -> tuple:
    """Air velocity NED [m/s] of a wind of `speed` blowing from `from_deg`."""
    a = math.radians(from_deg)
    return (-speed * math.cos(a), -speed * math.sin(a), 0.0)


class WindModel:
    """Mean wind from the ``environment.wind`` config section."""

    def __init__(self, wind_cfg):
        self.kind = wind_cfg.model
        if self.kind == "constant":
            self.const = from_direction_to_ned(wind_cfg.speed_mps, wind_cfg.from_direction_deg)
        elif self.kind == "table":
            self.h = tuple(wind_cfg.altitude_m)
            vec = [from_direction_to_ned(s, d) for s, d in zip(wind_cfg.speed_table_mps,
                                                               wind_cfg.from_direction_table_deg)]
            self.n = tuple(v[0] for v in vec)
            self.e = tuple(v[1] for v in vec)

    def at(self, height_agl_m: float) -> tuple:
        """Mean wind NED [m/s] at a height above the launch site [m]."""
        if self.kind == "none":
            return (0.0, 0.0, 0.0)
        if self.kind == "constant":
            return self.const
        h = self.h
        if height_agl_m <= h[0]:
            return (self.n[0], self.e[0], 0.0)
        if height_agl_m >= h[-1]:
            return (self.n[-1], self.e[-1], 0.0)
        i = bisect.bisect_right(h, height_agl_m) - 1
        f = (height_agl_m - h[i]) / (h[i + 1] - h[i])
        return (self.n[i] + f * (self.n[i + 1] - self.n[i]), self.e[i] + f * (self.e[i + 1] - self.e[i]), 0.0)
