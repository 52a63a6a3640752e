"""Environment model: atmosphere, mean wind, discrete gust and turbulence at the vehicle.

One ``step`` per exchange step (the gust's distance and the turbulence filters advance
once per step, from the state's air-relative speed, so the sample sequence depends only
on the seed and the trajectory, never on wall-clock timing). ``sample`` gives the
deterministic parts (atmosphere, mean wind) at any altitude, for stage evaluations.
"""
from __future__ import annotations

import math
from dataclasses import replace

from rocket_core.rng import stream
from rocket_core.sounding import read_sounding
from rocket_core.types import EnvironmentSample

from .atmosphere import R_AIR, GAMMA, SUTHERLAND_BETA, SUTHERLAND_S, AtmosphereState, geopotential, us76
from .gust import DiscreteGust
from .mil_hdbk_310 import MilHdbk310
from .turbulence import VonKarman
from .wind import WindModel

FT20 = 20 * 0.3048
TURBULENCE_STREAM = "environment/turbulence"


class EnvironmentModel:
    """Environment of one mission config."""

    def __init__(self, cfg):
        e = cfg.environment
        self.sounding = read_sounding(cfg.resolve(e.sounding_file), cfg.launch.altitude_m) if e.sounding_file else None
        self.wind = WindModel(e.wind, self.sounding)
        self.mil310 = (MilHdbk310(e.mil_hdbk_310.extreme, e.mil_hdbk_310.frequency_percent,
                                  e.mil_hdbk_310.extreme_altitude_km) if e.atmosphere == "mil_hdbk_310" else None)
        self.gust = DiscreteGust(e.gust)
        self.gust_state = self.gust.initial_state()
        self.dt = cfg.mission.exchange_step_s
        t = e.turbulence
        self.turb = None
        if t.enabled:
            f = cfg.vehicle.fins
            span = t.span_m if t.span_m is not None else 2.0 * f.span_m + cfg.vehicle.body.diameter_m
            w20 = t.wind_at_20ft_mps if t.wind_at_20ft_mps is not None else self.wind.speed_at(FT20)
            self.turb = VonKarman(self.dt, w20, t.probability_of_exceedance, span, t.angular_rates,
                                  stream(cfg.mission.seed, TURBULENCE_STREAM), t.intensity_factor)

    def atmosphere(self, altitude_m: float, height_agl_m: float) -> AtmosphereState:
        """Model atmosphere, replaced by the sounding's T and p inside its height range."""
        if self.sounding is not None:
            tp = self.sounding.atmosphere(height_agl_m)
            if tp is not None:
                t, p = tp
                return AtmosphereState(t, p, p / (R_AIR * t), math.sqrt(GAMMA * R_AIR * t),
                                       SUTHERLAND_BETA * t ** 1.5 / (t + SUTHERLAND_S), geopotential(altitude_m))
        if self.mil310 is not None:
            return self.mil310.at(altitude_m)
        return us76(altitude_m)

    def sample(self, t: float, step: int, altitude_m: float, height_agl_m: float) -> EnvironmentSample:
        """Atmosphere and mean wind (no gust, no turbulence) at a geometric altitude [m]."""
        a = self.atmosphere(altitude_m, height_agl_m)
        return EnvironmentSample(t, step, a.temperature, a.pressure, a.density, a.speed_of_sound, a.viscosity,
                                 a.geopotential_altitude, self.wind.at(height_agl_m))

    def step(self, state) -> EnvironmentSample:
        """Full environment at the published state of step k; advances gust and turbulence."""
        base = self.sample(state.t, state.step, state.altitude_m, state.height_agl_m)
        v_air = math.sqrt(sum((a - b) ** 2 for a, b in zip(state.velocity_ned, base.wind_ned)))
        gust = self.gust.value(self.gust_state)
        self.gust_state = self.gust.step(self.gust_state, state.t, state.height_agl_m, v_air, self.dt)
        if self.turb is None:
            return replace(base, gust_body=gust)
        ts = self.turb.step(max(state.height_agl_m, 0.0), v_air)
        return replace(base, gust_body=gust, turbulence_body=ts.velocity_body, turbulence_rates=ts.rates_body,
                       turbulence_sigma=ts.sigma, turbulence_length=ts.lengths)


