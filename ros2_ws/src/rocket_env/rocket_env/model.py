"""Environment model: atmosphere, mean wind, discrete gust and turbulence at the vehicle.

The model protocol (``rocket_core.protocol``): ``build(cfg) -> (model, state0)`` once, then
``model.step(state, vehicle) -> (state, EnvironmentSample)`` once per exchange step. The
model is frozen; the gust's distance, the turbulence filters and the turbulence noise
stream are the ``EnvironmentState`` (they advance once per step, from the vehicle's
air-relative speed, so the sample sequence depends only on the seed and the trajectory,
never on wall-clock timing). ``sample`` gives the deterministic parts (atmosphere, mean
wind) at any altitude, for stage evaluations.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

from rocket_core.rng import stream
from rocket_core.sounding import read_sounding
from rocket_core.types import EnvironmentSample

from .atmosphere import R_AIR, GAMMA, SUTHERLAND_BETA, SUTHERLAND_S, AtmosphereState, geopotential, us76
from .gust import DiscreteGust
from .mil_hdbk_310 import MilHdbk310
from .gust import GustState
from .turbulence import ZERO_STATE, VonKarman
from .wind import WindModel

FT20 = 20 * 0.3048
TURBULENCE_STREAM = "environment/turbulence"


@dataclass(frozen=True)
class EnvironmentState:
    """What the environment carries from one exchange step to the next.

    rng: the turbulence noise stream (numpy Generator, None without turbulence). Its position is
    the one part of the state that lives in an object: ``step`` draws from it, so a state is
    stepped once (``copy.deepcopy`` a state to branch a flight)."""

    gust: GustState = GustState()
    turbulence_filters: tuple = ZERO_STATE
    rng: object = None


def build(cfg) -> tuple:
    """(EnvironmentModel, its initial EnvironmentState) of a mission config."""
    model = EnvironmentModel.from_config(cfg)
    return model, model.initial_state()


class EnvironmentModel:
    """Environment of the ``environment`` section of a mission (frozen once built; the state is
    ``EnvironmentState``).

    Parameters
    ----------
    env_cfg : the ``environment`` section
    dt : exchange step [s] (the gust and the turbulence filters advance by it)
    seed : mission seed (the turbulence stream)
    default_span_m : the turbulence span where ``turbulence.span_m`` is not set [m]
    sounding : the sounding the section names, read (``rocket_core.sounding``), or None
    """

    @classmethod
    def from_config(cls, cfg) -> "EnvironmentModel":
        """The environment of a mission config: its section, the exchange step, the seed, the fin span."""
        e = cfg.environment
        sounding = read_sounding(cfg.resolve(e.sounding_file), cfg.launch.altitude_m) if e.sounding_file else None
        v = cfg.vehicle
        return cls(e, cfg.mission.exchange_step_s, cfg.mission.seed, 2.0 * v.fins.span_m + v.body.diameter_m, sounding)

    def __init__(self, env_cfg, dt: float, seed: int, default_span_m: float, sounding=None):
        e = env_cfg
        self.sounding = sounding
        self.wind = WindModel(e.wind, self.sounding)
        self.mil310 = (MilHdbk310(e.mil_hdbk_310.extreme, e.mil_hdbk_310.frequency_percent,
                                  e.mil_hdbk_310.extreme_altitude_km) if e.atmosphere == "mil_hdbk_310" else None)
        self.gust = DiscreteGust(e.gust)
        self.seed = seed
        self.dt = dt
        t = e.turbulence
        self.turb = None
        if t.enabled:
            span = t.span_m if t.span_m is not None else default_span_m
            w20 = t.wind_at_20ft_mps if t.wind_at_20ft_mps is not None else self.wind.speed_at(FT20)
            self.turb = VonKarman(self.dt, w20, t.probability_of_exceedance, span, t.angular_rates,
                                  t.intensity_factor)

    def initial_state(self) -> EnvironmentState:
        """Gust not started, turbulence filters at rest, the turbulence stream of mission.seed."""
        rng = stream(self.seed, TURBULENCE_STREAM) if self.turb is not None else None
        return EnvironmentState(self.gust.initial_state(), ZERO_STATE, rng)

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

    def step(self, es: EnvironmentState, state) -> tuple:
        """(EnvironmentState, EnvironmentSample): the full environment at the published vehicle state
        of step k, and the gust and turbulence advanced over the step."""
        base = self.sample(state.t, state.step, state.altitude_m, state.height_agl_m)
        v_air = math.sqrt(sum((a - b) ** 2 for a, b in zip(state.velocity_ned, base.wind_ned)))
        gust = self.gust.value(es.gust)
        gs = self.gust.step(es.gust, state.t, state.height_agl_m, v_air, self.dt)
        if self.turb is None:
            return EnvironmentState(gs, es.turbulence_filters, es.rng), replace(base, gust_body=gust)
        z, ts = self.turb.step(es.turbulence_filters, es.rng, max(state.height_agl_m, 0.0), v_air)
        return EnvironmentState(gs, z, es.rng), replace(
            base, gust_body=gust, turbulence_body=ts.velocity_body, turbulence_rates=ts.rates_body,
            turbulence_sigma=ts.sigma, turbulence_length=ts.lengths)
