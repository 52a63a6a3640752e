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

from rocket_core.jit import kernel


@kernel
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
        self.cfg = c = gust_cfg
        self.enabled = gust_cfg.enabled
        nan = math.nan
        self._params = (bool(self.enabled), tuple(float(v) for v in c.length_m),
                        tuple(float(v) for v in c.amplitude_mps), tuple(1.0 if a else 0.0 for a in c.axes),
                        nan if c.start_time_s is None else float(c.start_time_s),
                        nan if c.start_height_m is None else float(c.start_height_m))

    def initial_state(self) -> GustState:
        return GustState()

    def kernel_params(self) -> tuple:
        """(enabled, lengths, amplitudes, axes as 0/1, start time, start height; NaN: not set) of the kernels
        (built once: the config is frozen)."""
        return self._params

    def triggered(self, t: float, height_agl_m: float) -> bool:
        _, _, _, _, t0, h0 = self.kernel_params()
        return gust_triggered(t, height_agl_m, t0, h0)

    def value(self, s: GustState) -> tuple:
        """Gust velocity in body axes [m/s] at the state's distance."""
        on, lengths, amps, axes, _, _ = self.kernel_params()
        return gust_value(on, s.started, s.distance_m, lengths, amps, axes)

    def step(self, s: GustState, t: float, height_agl_m: float, airspeed_mps: float, dt: float) -> GustState:
        """Advance over one exchange step flown at `airspeed_mps`."""
        on, _, _, _, t0, h0 = self.kernel_params()
        return GustState(*gust_advance(on, s.started, s.distance_m, t, height_agl_m, airspeed_mps, dt, t0, h0))


@kernel
def gust_triggered(t, height_agl_m, start_time_s, start_height_m) -> bool:
    """The gust starts at a sim time or when the vehicle climbs through a height (NaN: not used)."""
    if not math.isnan(start_time_s) and t >= start_time_s - 1e-12:
        return True
    return not math.isnan(start_height_m) and height_agl_m >= start_height_m


@kernel
def gust_value(enabled, started, distance_m, lengths, amplitudes, axes) -> tuple:
    """Gust velocity in body axes [m/s] at the distance flown since it started (eq. 9 per axis)."""
    if not (enabled and started):
        return (0.0, 0.0, 0.0)
    return (one_minus_cosine(distance_m, lengths[0], amplitudes[0]) if axes[0] != 0.0 else 0.0,
            one_minus_cosine(distance_m, lengths[1], amplitudes[1]) if axes[1] != 0.0 else 0.0,
            one_minus_cosine(distance_m, lengths[2], amplitudes[2]) if axes[2] != 0.0 else 0.0)


@kernel
def gust_advance(enabled, started, distance_m, t, height_agl_m, airspeed_mps, dt, start_time_s, start_height_m):
    """(started, distance) after one exchange step flown at airspeed_mps."""
    if not enabled:
        return started, distance_m
    if not started:
        if gust_triggered(t, height_agl_m, start_time_s, start_height_m):
            return True, 0.0
        return False, distance_m
    return True, distance_m + airspeed_mps * dt
