"""The ``environment`` section of the mission config: atmosphere, wind, gust, turbulence."""
from __future__ import annotations

from typing import List, Literal, Optional

from pydantic import Field, model_validator

from .config_base import _Strict


class WindCfg(_Strict):
    """Mean wind. Directions are meteorological: where the wind comes FROM, clockwise from north."""

    model: Literal["none", "constant", "power_law", "logarithmic", "table", "sounding"] = "none"
    speed_mps: float = Field(default=0.0, ge=0, le=150, description="constant, or at the reference height")
    from_direction_deg: float = Field(default=0.0, ge=0, lt=360)
    reference_height_m: float = Field(default=10.0, gt=0, le=1000, description="boundary layers")
    power_law_exponent: float = Field(default=1.0 / 7.0, gt=0, le=1)
    roughness_length_m: float = Field(default=0.03, gt=0, le=10, description="logarithmic profile z0")
    altitude_m: List[float] = Field(default_factory=list, description="table: height above the site")
    speed_table_mps: List[float] = Field(default_factory=list)
    from_direction_table_deg: List[float] = Field(default_factory=list)

    @model_validator(mode="after")
    def _table(self):
        if self.model == "table":
            n = len(self.altitude_m)
            if n < 2:
                raise ValueError("wind table needs at least 2 rows in altitude_m")
            if len(self.speed_table_mps) != n or len(self.from_direction_table_deg) != n:
                raise ValueError(
                    f"wind table columns differ in length: altitude_m {n}, speed_table_mps "
                    f"{len(self.speed_table_mps)}, from_direction_table_deg {len(self.from_direction_table_deg)}")
            if any(b <= a for a, b in zip(self.altitude_m, self.altitude_m[1:])):
                raise ValueError("wind table altitude_m must increase strictly")
            if any(not (0 <= s <= 150) for s in self.speed_table_mps):
                raise ValueError("wind table speed_table_mps values must lie in [0, 150] m/s")
            if any(not (0 <= d < 360) for d in self.from_direction_table_deg):
                raise ValueError("wind table from_direction_table_deg values must lie in [0, 360) deg")
        return self


class Mil310Cfg(_Strict):
    extreme: Literal["high_temperature", "low_temperature", "high_density", "low_density"] = "high_temperature"
    frequency_percent: Literal[1, 10] = 1
    extreme_altitude_km: Literal[5, 10, 20, 30, 40] = 10


class GustCfg(_Strict):
    """Discrete 1-cosine gust (eq. 9); defaults of Simulink's Discrete Wind Gust block."""

    enabled: bool = False
    start_time_s: Optional[float] = Field(default=5.0, ge=0)
    start_height_m: Optional[float] = Field(default=None, ge=0, description="height above the site")
    length_m: List[float] = Field(default_factory=lambda: [120.0, 120.0, 80.0])
    amplitude_mps: List[float] = Field(default_factory=lambda: [3.5, 3.5, 3.0])
    axes: List[bool] = Field(default_factory=lambda: [True, True, True])

    @model_validator(mode="after")
    def _three(self):
        for name in ("length_m", "amplitude_mps", "axes"):
            if len(getattr(self, name)) != 3:
                raise ValueError(f"gust.{name} needs 3 values (body u, v, w), got {getattr(self, name)}")
        if any(v <= 0 for v in self.length_m):
            raise ValueError(f"gust.length_m = {self.length_m}: lengths must be > 0 m")
        if any(abs(v) > 50 for v in self.amplitude_mps):
            raise ValueError(f"gust.amplitude_mps = {self.amplitude_mps}: accepted -50 to 50 m/s")
        if self.start_time_s is None and self.start_height_m is None:
            raise ValueError("gust needs start_time_s or start_height_m")
        return self


class TurbulenceCfg(_Strict):
    """Von Karman turbulence, MIL-HDBK-1797 scale lengths and intensities."""

    enabled: bool = False
    probability_of_exceedance: Literal[0.2, 0.1, 0.01, 0.001, 0.0001, 0.00001, 0.000001] = 0.001
    wind_at_20ft_mps: Optional[float] = Field(default=None, ge=0, le=100,
                                              description="low-altitude intensity; default: the mean wind at 20 ft")
    angular_rates: bool = True
    span_m: Optional[float] = Field(default=None, gt=0, le=100, description="b of eqs 11-15; default fin tip to tip")
    intensity_factor: float = Field(default=1.0, gt=0, le=10, description="multiplies every sigma (Monte Carlo)")


class EnvironmentCfg(_Strict):
    atmosphere: Literal["us76", "mil_hdbk_310"] = "us76"
    mil_hdbk_310: Mil310Cfg = Mil310Cfg()
    sounding_file: Optional[str] = Field(default=None, description="radiosonde listing; its TEMP/PRES replace the model")
    wind: WindCfg = WindCfg()
    gust: GustCfg = GustCfg(enabled=False)
    turbulence: TurbulenceCfg = TurbulenceCfg()

    @model_validator(mode="after")
    def _sounding(self):
        if self.wind.model == "sounding" and not self.sounding_file:
            raise ValueError("wind.model = 'sounding' needs environment.sounding_file")
        return self
