"""Discrete 1-cosine gust (paper eq. 9, MIL-HDBK-1797), one per body axis.

V(x) = 0 for x < 0; V_m / 2 (1 - cos(pi x / d_m)) for 0 <= x <= d_m; V_m for x > d_m, with
x the distance flown through the air since the gust started (the Simulink block integrates
the airspeed) and d_m, V_m the gust length and amplitude of each axis. Defaults are the
Simulink Discrete Wind Gust block's: lengths 120, 120, 80 m; amplitudes 3.5, 3.5, 3.0 m/s.
The gust starts at a sim time or when the vehicle climbs through a height above the site.
"""
from __future__ import annotations

import math
from dataclasses import dataclass


def one_minus_cosine(x: float, length: float, amplitude: float) -> float:
    """Eq. 9 at distance x [m]."""
    if x < 0.0:
        return 0.0
    if x <= length:
        return 0.5 * amplitude * (1.0 - math.cos(math.pi * x / length))
    return amplitude


@dataclass(frozen=True)
class GustState:
    started: bool = False
    distance_m: float = 0.0


class DiscreteGust:
    """1-cosine gust of the ``environment.gust`` config (body-axis velocities u, v, w)."""

    def __init__(self, gust_cfg):
        self.cfg = gust_cfg
        self.enabled = gust_cfg.enabled

    def initial_state(self) -> GustState:
        return GustState()

    def triggered(self, t: float, height_agl_m: float) -> bool:
        c = self.cfg
        if c.start_time_s is not None and t >= c.start_time_s - 1e-12:
            return True
        return c.start_height_m is not None and height_agl_m >= c.start_height_m

    def value(self, s: GustState) -> tuple:
        """Gust velocity in body axes [m/s] at the state's distance."""
        if not (self.enabled and s.started):
            return (0.0, 0.0, 0.0)
        c = self.cfg
        return tuple(one_minus_cosine(s.distance_m, c.length_m[i], c.amplitude_mps[i]) if c.axes[i] else 0.0
                     for i in range(3))

    def step(self, s: GustState, t: float, height_agl_m: float, airspeed_mps: float, dt: float) -> GustState:
        """Advance over one exchange step flown at `airspeed_mps`."""
        if not self.enabled:
            return s
        if not s.started:
            return GustState(True, 0.0) if self.triggered(t, height_agl_m) else s
        return GustState(True, s.distance_m + airspeed_mps * dt)
