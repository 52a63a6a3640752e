"""The ``dispersion`` section of the mission config: what a Monte Carlo run varies, and how.

The default is the paper's Table 6, applied as its Table 3 says (multiplication for the
coefficients, the CG, the parachute drag and the thrust; addition for the launch angles).
A ``variables`` mapping given in the config replaces the default set as a whole, so that
a run disperses exactly what it names. Each variable has a distribution:

* ``normal``: ``mean``, ``sigma`` (>= 0)
* ``uniform``: ``low`` < ``high``
* ``triangular``: ``low`` <= ``mode`` <= ``high``, ``low`` < ``high``
* ``choice`` (the atmosphere only): ``values`` from the accepted names, ``weights`` (default equal)
"""
from __future__ import annotations

from typing import Dict, List, Literal, Optional

from pydantic import Field, field_validator, model_validator

from .config_base import _Strict

# name -> (how it is applied, nominal value, meaning)
VARIABLES = {
    "drag_factor": ("multiplication", 1.0, "axial-force coefficient C_A and its slopes (Table 6: drag)"),
    "normal_force_factor": ("multiplication", 1.0, "C_N, C_Y and their moments, CP kept (Table 6: lift)"),
    "cg_factor": ("multiplication", 1.0, "CG position from the nose; moments moved to it (Table 6)"),
    "parachute_cd_factor": ("multiplication", 1.0, "both canopies' C_D S (Table 6)"),
    "thrust_factor": ("multiplication", 1.0, "the thrust curve (Table 6)"),
    "elevation_offset_deg": ("addition", 0.0, "launch elevation (Table 6: declination launch angle)"),
    "azimuth_offset_deg": ("addition", 0.0, "launch azimuth (Table 6)"),
    "total_impulse_factor": ("multiplication", 1.0, "total impulse at the same burn time (thrust scaled)"),
    "burn_time_factor": ("multiplication", 1.0, "burn time at the same total impulse (curve stretched)"),
    "dry_mass_factor": ("multiplication", 1.0, "all fixed (non-propellant) mass and inertia, dry CG kept"),
    "ejection_delay_s": ("addition", 0.0, "added to the drogue's deployment delay"),
    "wind_speed_factor": ("multiplication", 1.0, "the mean wind profile's speed"),
    "wind_direction_offset_deg": ("addition", 0.0, "the mean wind profile's direction (clockwise)"),
    "added_wind_speed_mps": ("addition", 0.0, "a uniform wind added to the mean wind"),
    "added_wind_from_deg": ("addition", 0.0, "where that uniform wind blows from (clockwise from north)"),
    "atmosphere": ("choice", "nominal", "the model atmosphere of the flight"),
    "turbulence_intensity_factor": ("multiplication", 1.0, "every turbulence sigma (environment.turbulence on)"),
}
ATMOSPHERE_CHOICES = ("us76", "mil_hdbk_310", "hot_day", "cold_day")
# not variables: with environment.turbulence on, every flight has its own turbulence stream
NOT_YET = {"turbulence_seed": "each flight draws its own turbulence seed (column input_turbulence_seed) whenever "
                              "environment.turbulence.enabled is true"}


class VariableCfg(_Strict):
    distribution: Literal["normal", "uniform", "triangular", "choice"]
    mean: Optional[float] = None
    sigma: Optional[float] = Field(default=None, ge=0, description="standard deviation (normal)")
    low: Optional[float] = None
    high: Optional[float] = None
    mode: Optional[float] = None
    values: List[str] = Field(default_factory=list, description="choice: the names drawn from")
    weights: List[float] = Field(default_factory=list, description="choice: relative weights (default equal)")

    @model_validator(mode="after")
    def _parameters(self):
        d = self.distribution
        if d == "normal" and (self.mean is None or self.sigma is None):
            raise ValueError("distribution 'normal' needs mean and sigma (sigma >= 0)")
        if d in ("uniform", "triangular"):
            if self.low is None or self.high is None or not self.low < self.high:
                raise ValueError(f"distribution {d!r} needs low < high, got low = {self.low}, high = {self.high}")
            if d == "triangular" and (self.mode is None or not self.low <= self.mode <= self.high):
                raise ValueError(f"distribution 'triangular' needs low <= mode <= high, got mode = {self.mode}")
        if d == "choice":
            if not self.values:
                raise ValueError("distribution 'choice' needs values")
            if self.weights and (len(self.weights) != len(self.values) or any(w < 0 for w in self.weights)
                                 or sum(self.weights) <= 0):
                raise ValueError(f"weights = {self.weights}: accepted one weight >= 0 per value "
                                 f"({len(self.values)}), not all zero")
        return self


def table6() -> dict:
    """The paper's Table 6."""
    return {
        "drag_factor": VariableCfg(distribution="normal", mean=1.0, sigma=0.004),
        "normal_force_factor": VariableCfg(distribution="normal", mean=1.0, sigma=0.0315),
        "cg_factor": VariableCfg(distribution="normal", mean=1.0, sigma=0.00612),
        "parachute_cd_factor": VariableCfg(distribution="normal", mean=1.0, sigma=0.1),
        "thrust_factor": VariableCfg(distribution="normal", mean=1.0, sigma=0.0011),
        "elevation_offset_deg": VariableCfg(distribution="normal", mean=0.0, sigma=1.0),
        "azimuth_offset_deg": VariableCfg(distribution="normal", mean=0.0, sigma=1.0),
    }


class DispersionCfg(_Strict):
    """Monte Carlo settings; see the module docstring."""

    sampler: Literal["mc", "lhs", "sobol"] = Field(default="mc", description="plain Monte Carlo, Latin hypercube, "
                                                                           "scrambled Sobol (scipy.stats.qmc)")
    flights: int = Field(default=100, ge=1, le=10_000_000, description="flights of a run (--flights overrides)")
    seed: Optional[int] = Field(default=None, ge=0, le=2**63 - 1, description="default: mission.seed")
    batch_size: int = Field(default=64, ge=1, le=100_000, description="flights per Dask task")
    variables: Dict[str, VariableCfg] = Field(default_factory=table6)

    @field_validator("variables")
    @classmethod
    def _known(cls, v):
        for name, var in v.items():
            if name in NOT_YET:
                raise ValueError(f"variables.{name}: {NOT_YET[name]}; accepted: {', '.join(VARIABLES)}")
            if name not in VARIABLES:
                raise ValueError(f"variables.{name}: unknown variable; accepted: {', '.join(VARIABLES)}")
            if (var.distribution == "choice") != (name == "atmosphere"):
                raise ValueError(f"variables.{name}.distribution = {var.distribution!r}: accepted "
                                 + ("'choice'" if name == "atmosphere" else "'normal', 'uniform', 'triangular'"))
            if name == "atmosphere":
                bad = [x for x in var.values if x not in ATMOSPHERE_CHOICES]
                if bad:
                    raise ValueError(f"variables.atmosphere.values = {bad}: accepted {', '.join(ATMOSPHERE_CHOICES)}")
        return v
