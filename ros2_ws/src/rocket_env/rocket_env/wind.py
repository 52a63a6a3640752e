"""Mean wind: none, constant, power-law or logarithmic boundary layer, a table, or a sounding.

Directions follow the meteorological convention: the direction the wind blows FROM,
clockwise from north; the returned vector is the air velocity in NED (where it goes).
Heights are above the launch site. Tables and soundings are interpolated linearly in the
north and east components (no wrap-around at 360 deg) and held beyond their ends.
Boundary layers: power law V = V_ref (h / h_ref)^alpha; logarithmic
V = V_ref ln(h / z0) / ln(h_ref / z0), zero at and below the roughness length z0.
"""
from __future__ import annotations

import math

from rocket_core.interp import search
from rocket_core.jit import kernel

KINDS = {"none": 0, "constant": 1, "power_law": 2, "logarithmic": 3, "table": 4, "sounding": 4}


@kernel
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
        return profile_at(self.h, self.n, self.e, h)


@kernel
def profile_at(hs, ns, es, h) -> tuple:
    """Wind NED of a piecewise-linear north/east profile against height, held beyond its ends."""
    n = len(hs)
    if not h > hs[0]:                 # also NaN: compiled code must not index past the table
        return (ns[0], es[0], 0.0)
    if h >= hs[n - 1]:
        return (ns[n - 1], es[n - 1], 0.0)
    i = search(hs, h)
    f = (h - hs[i]) / (hs[i + 1] - hs[i])
    return (ns[i] + f * (ns[i + 1] - ns[i]), es[i] + f * (es[i + 1] - es[i]), 0.0)


@kernel
def boundary_layer_speed(kind, h, speed, reference_height, exponent, roughness) -> float:
    """Power-law (kind 2) or logarithmic (kind 3) mean wind speed [m/s] at height h above the site."""
    if kind == 2:
        return speed * (max(h, 0.0) / reference_height) ** exponent
    if h <= roughness:
        return 0.0
    return speed * math.log(h / roughness) / math.log(reference_height / roughness)


@kernel
def wind_ned_at(kind, h, speed, from_deg, reference_height, exponent, roughness, hs, ns, es) -> tuple:
    """Mean wind NED [m/s] at height h above the site for a wind model of code ``KINDS[model]``."""
    if kind == 0:
        return (0.0, 0.0, 0.0)
    if kind == 1:
        return from_direction_to_ned(speed, from_deg)
    if kind == 2 or kind == 3:
        return from_direction_to_ned(boundary_layer_speed(kind, h, speed, reference_height, exponent, roughness),
                                     from_deg)
    return profile_at(hs, ns, es, h)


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

    def kernel_params(self) -> tuple:
        """(kind code, speed, from, reference height, exponent, roughness, heights, north, east) of
        :func:`wind_ned_at`."""
        c = self.cfg
        prof = getattr(self, "profile", None)
        hs, ns, es = (prof.h, prof.n, prof.e) if prof is not None else ((0.0, 1.0), (0.0, 0.0), (0.0, 0.0))
        return (KINDS[self.kind], c.speed_mps, c.from_direction_deg, c.reference_height_m, c.power_law_exponent,
                c.roughness_length_m, hs, ns, es)

    def speed_at(self, h: float) -> float:
        """Mean wind speed [m/s] at height h above the site (boundary-layer models)."""
        c = self.cfg
        if self.kind in ("power_law", "logarithmic"):
            return boundary_layer_speed(KINDS[self.kind], h, c.speed_mps, c.reference_height_m, c.power_law_exponent,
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
