"""The structure section of the mission file: beam FE model, modes and aeroelastic coupling."""
from __future__ import annotations

from typing import List, Literal, Optional

from pydantic import Field, model_validator

from .config_base import _Strict


class JointCfg(_Strict):
    """A rotational spring between two sections (coupler, bolted interface)."""

    position_from_nose_m: float = Field(ge=0, le=50)
    stiffness_nm_per_rad: float = Field(gt=0, le=1e12)


class ModelUpdateCfg(_Strict):
    """Fit structural parameters so that the fully fuelled elastic frequencies match targets."""

    targets_hz: List[float] = Field(min_length=1, max_length=6,
                                    description="first elastic frequencies to match, fully fuelled, ascending")
    parameters: List[Literal["joint_stiffness", "modulus_scale"]] = Field(min_length=1, max_length=2)

    @model_validator(mode="after")
    def _check(self):
        t = self.targets_hz
        if any(v <= 0 for v in t) or any(b < a for a, b in zip(t, t[1:])):
            raise ValueError(f"targets_hz = {t}: accepted positive frequencies in ascending order")
        if len(set(self.parameters)) != len(self.parameters):
            raise ValueError(f"parameters = {self.parameters}: each parameter at most once")
        if len(self.parameters) > len(t):
            raise ValueError(f"{len(self.parameters)} parameters cannot be fitted to {len(t)} target frequency(ies)")
        return self


class StructureCfg(_Strict):
    """Free-free Euler-Bernoulli beam of nose, body tube and boattail (rocket_aero.structure)."""

    enabled: bool = True
    element_size_m: float = Field(default=0.03, ge=0.002, le=1.0)
    nose_wall_thickness_m: Optional[float] = Field(default=None, gt=0, le=0.1,
                                                   description="default: the body tube's wall")
    boattail_wall_thickness_m: Optional[float] = Field(default=None, gt=0, le=0.1,
                                                       description="default: the body tube's wall")
    modulus_scale: float = Field(default=1.0, gt=0, le=10, description="multiplies every Young's modulus")
    joints: List[JointCfg] = Field(default_factory=list)
    modes: int = Field(default=4, ge=1, le=12, description="elastic modes retained per bending plane")
    basis_size: int = Field(default=8, ge=1, le=40, description="SVD basis vectors over the burn (eqs 41-43)")
    snapshots: int = Field(default=8, ge=2, le=60, description="burn times of the exact modal analyses")
    damping_ratio: float = Field(default=0.02, ge=0, lt=1, description="Z of eq. 38, every mode")
    coupling: Literal["none", "one_way", "two_way"] = Field(
        default="one_way", description="feedback of the deformed shape's loads into the flight")
    model_update: Optional[ModelUpdateCfg] = None

    @model_validator(mode="after")
    def _check(self):
        if self.basis_size < self.modes:
            raise ValueError(f"basis_size = {self.basis_size} must be at least modes = {self.modes}")
        return self
