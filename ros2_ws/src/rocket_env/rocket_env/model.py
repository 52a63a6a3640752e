"""Environment model: atmosphere and mean wind at the vehicle, one pure step per exchange."""
from __future__ import annotations

from rocket_core.types import EnvironmentSample

from .atmosphere import us76
from .wind import WindModel


class EnvironmentModel:
    """Atmosphere (US76) and mean wind for one mission config."""

    def __init__(self, cfg):
        self.wind = WindModel(cfg.environment.wind)

    def sample(self, t: float, step: int, altitude_m: float, height_agl_m: float) -> EnvironmentSample:
        """Environment at a geometric altitude [m] (WGS-84 height used as geometric altitude)."""
        a = us76(altitude_m)
        return EnvironmentSample(t, step, a.temperature, a.pressure, a.density, a.speed_of_sound, a.viscosity,
                                 a.geopotential_altitude, self.wind.at(height_agl_m))

    def step(self, state) -> EnvironmentSample:
        """Environment at the vehicle state (VehicleState) of step k."""
        return self.sample(state.t, state.step, state.altitude_m, state.height_agl_m)
