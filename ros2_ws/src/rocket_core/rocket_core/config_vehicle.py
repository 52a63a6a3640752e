"""The ``vehicle`` section of the mission config: materials, nose, body, boattail, fins (planform and
cross-section), rail buttons, internal components and the motor, with the checks between them."""
from __future__ import annotations

from typing import List, Literal, Optional

from pydantic import Field, field_validator, model_validator

from .config_base import _Strict


class MaterialCfg(_Strict):
    density_kgpm3: float = Field(gt=10, le=25000)
    youngs_modulus_pa: float = Field(gt=1e6, le=1e12)
    poisson_ratio: float = Field(ge=0, lt=0.5)


class NoseProfileCfg(_Strict):
    """A measured or drawn nose: its outer radius at stations from the tip, joined by a monotone cubic."""
    stations_m: List[float] = Field(min_length=2, description="from the tip: 0 first, the nose's length last")
    radii_m: List[float] = Field(min_length=2, description="outer radius at each station: 0 at the tip")

    @model_validator(mode="after")
    def _shape(self):
        x, r = self.stations_m, self.radii_m
        if len(x) != len(r):
            raise ValueError(f"profile.stations_m has {len(x)} values and profile.radii_m {len(r)}: accepted one "
                             "radius per station")
        if x[0] != 0.0:
            raise ValueError(f"profile.stations_m[0] = {x[0]}: accepted 0 (the tip)")
        if any(b <= a for a, b in zip(x, x[1:])):
            raise ValueError(f"profile.stations_m = {x}: accepted strictly increasing stations")
        if r[0] != 0.0:
            raise ValueError(f"profile.radii_m[0] = {r[0]}: accepted 0 (a pointed tip)")
        if any(b < a for a, b in zip(r, r[1:])):
            raise ValueError(f"profile.radii_m = {r}: accepted radii that never decrease from the tip to the base")
        return self


class NoseCfg(_Strict):
    length_m: float = Field(gt=0, le=20)
    shape: Literal["von_karman", "tangent_ogive", "conical", "profile"] = "von_karman"
    material: str
    profile: Optional[NoseProfileCfg] = Field(None, description="shape: profile only; its last station at length_m")

    @model_validator(mode="after")
    def _profile(self):
        if self.shape == "profile":
            if self.profile is None:
                raise ValueError("nose.shape = 'profile' needs nose.profile (stations_m and radii_m from the tip)")
            last = self.profile.stations_m[-1]
            if abs(last - self.length_m) > 1e-6 * self.length_m:
                raise ValueError(f"nose.profile.stations_m ends at {last} m: accepted the nose's length_m = "
                                 f"{self.length_m} m")
        elif self.profile is not None:
            raise ValueError(f"nose.profile is given with nose.shape = {self.shape!r}: accepted with shape 'profile' "
                             "only")
        return self


class BodyCfg(_Strict):
    diameter_m: float = Field(gt=0.01, le=5)
    length_m: float = Field(gt=0, le=50)
    wall_thickness_m: float = Field(gt=0, le=0.1)
    material: str


class BoattailCfg(_Strict):
    length_m: float = Field(ge=0, le=5)
    aft_diameter_m: float = Field(gt=0, le=5)
    material: str


class FinsCfg(_Strict):
    count: int = Field(ge=2, le=8)
    root_chord_m: float = Field(gt=0, le=5)
    tip_chord_m: float = Field(ge=0, le=5)
    span_m: float = Field(gt=0, le=5, description="exposed semi-span, root to tip")
    sweep_length_m: float = Field(ge=-5, le=5, description="axial offset of the tip leading edge from the root leading edge")
    thickness_m: float = Field(gt=0, le=0.2)
    root_leading_edge_from_nose_m: float = Field(ge=0, le=50)
    cant_deg: float = Field(default=0.0, ge=-10, le=10)
    section: Literal["flat_plate", "airfoil", "wedge", "double_wedge", "hexagonal"] = Field(
        default="flat_plate",
        description="cross-section: flat_plate (its edges: leading_edge, trailing_edge), airfoil (a symmetric "
                    "closed section, biconvex in supersonic flow), wedge (sharp leading edge, a blunt trailing "
                    "edge of the full thickness), double_wedge (sharp edges, thickest at mid-chord), hexagonal "
                    "(flat with sharp chamfered edges: chamfer_chord_fraction)")
    leading_edge: Literal["rounded", "square"] = Field(default="rounded", description="flat_plate only")
    trailing_edge: Optional[Literal["rounded", "square"]] = Field(
        default=None, description="flat_plate only; default: as the leading edge")
    chamfer_chord_fraction: Optional[float] = Field(
        default=None, gt=0, le=0.5, description="hexagonal only: each chamfer's length (leading and trailing) over "
                                                "the chord")
    leading_edge_radius_m: Optional[float] = Field(
        default=None, gt=0, le=0.1, description="airfoil, wedge, double_wedge, hexagonal: the radius of a blunted "
                                                "leading edge (its pressure drag on its frontal area, twice the "
                                                "radius by the span); default sharp")
    material: str

    @field_validator("leading_edge", mode="before")
    @classmethod
    def _edge(cls, v):
        if v == "airfoil":
            raise ValueError("'airfoil' is a cross-section now: section: airfoil; leading_edge (rounded or square) "
                             "is the edge of a flat_plate")
        return v

    @model_validator(mode="after")
    def _section_fields(self):
        if self.section == "hexagonal" and self.chamfer_chord_fraction is None:
            raise ValueError("section hexagonal needs chamfer_chord_fraction (each chamfer's length over the "
                             "chord, 0 < f <= 0.5)")
        if self.section != "hexagonal" and self.chamfer_chord_fraction is not None:
            raise ValueError(f"chamfer_chord_fraction applies to section hexagonal, not {self.section}")
        if self.leading_edge_radius_m is not None:
            if self.section == "flat_plate":
                raise ValueError("leading_edge_radius_m applies to the sharp sections (airfoil, wedge, double_wedge, "
                                 "hexagonal); a flat_plate's leading edge is its full thickness: leading_edge rounded "
                                 "or square")
            if self.leading_edge_radius_m > 0.5 * self.thickness_m:
                raise ValueError(f"leading_edge_radius_m = {self.leading_edge_radius_m} m is more than half the fin's "
                                 f"thickness_m = {self.thickness_m} m: a leading edge at most as blunt as the fin is "
                                 f"thick (0 < r <= t / 2)")
        # a flat plate's edge fields away from their defaults (the defaults themselves pass: a config written back
        # from a loaded one, as the Monte Carlo and the datasets do, holds every field)
        edges = [n for n, away in (("leading_edge", self.leading_edge != "rounded"),
                                   ("trailing_edge", self.trailing_edge is not None)) if away]
        if self.section != "flat_plate" and edges:
            raise ValueError(f"{' and '.join(edges)} appl{'y' if len(edges) > 1 else 'ies'} to section flat_plate "
                             f"only; section {self.section} has edges of its own (remove the field)")
        return self


class RailButtonsCfg(_Strict):
    """Rail buttons (or lugs): drag as OpenRocket's launch-lug term."""

    count: int = Field(default=2, ge=0, le=8)
    diameter_m: float = Field(default=0.0159, gt=0, le=0.2)
    height_m: float = Field(default=0.0122, gt=0, le=0.2)


class ComponentCfg(_Strict):
    """An internal non-structural mass, modelled as a solid cylinder on the axis."""

    name: str
    mass_kg: float = Field(gt=0, le=1e4)
    length_m: float = Field(gt=0, le=50)
    radius_m: float = Field(gt=0, le=5)
    position_from_nose_m: float = Field(ge=0, le=50, description="centroid")
    inertia_kgm2: Optional[List[float]] = Field(default=None, description="[Ixx, Iyy, Izz] about the own centroid; default: solid cylinder")

    @model_validator(mode="after")
    def _physical_inertia(self):
        if self.inertia_kgm2 is None:
            return self
        if len(self.inertia_kgm2) != 3:
            raise ValueError(f"inertia_kgm2 must have 3 values [Ixx, Iyy, Izz], got {len(self.inertia_kgm2)}")
        ixx, iyy, izz = self.inertia_kgm2
        m, r, half = self.mass_kg, self.radius_m, 0.5 * self.length_m
        # Largest possible values for any mass distribution inside the cylinder:
        # all mass on the rim (axial) or on the rim of the end faces (transverse).
        ax_max = m * r * r
        tr_max = m * (r * r + half * half)
        if any(v < 0 for v in (ixx, iyy, izz)):
            raise ValueError(f"inertia_kgm2 = {self.inertia_kgm2}: moments of inertia must be >= 0")
        if ixx > ax_max * (1 + 1e-9):
            raise ValueError(
                f"inertia_kgm2[0] (Ixx) = {ixx:g} kg m^2 is impossible for {m:g} kg inside a cylinder of "
                f"radius {r:g} m: accepted 0 <= Ixx <= m r^2 = {ax_max:.4g} kg m^2")
        for label, v in (("[1] (Iyy)", iyy), ("[2] (Izz)", izz)):
            if v > tr_max * (1 + 1e-9):
                solid = m * (3 * r * r + self.length_m ** 2) / 12
                raise ValueError(
                    f"inertia_kgm2{label} = {v:g} kg m^2 is impossible for {m:g} kg inside a cylinder of "
                    f"length {self.length_m:g} m and radius {r:g} m: accepted 0 <= I <= m (r^2 + L^2/4) = "
                    f"{tr_max:.4g} kg m^2 (a solid cylinder gives {solid:.4g})")
        if ixx > iyy + izz + 1e-12 or iyy > ixx + izz + 1e-12 or izz > ixx + iyy + 1e-12:
            raise ValueError(f"inertia_kgm2 = {self.inertia_kgm2} violates the triangle inequality of principal moments")
        return self


class MotorCfg(_Strict):
    eng_file: str = Field(description="RASP .eng thrust curve, relative to the config file")
    rse_file: Optional[str] = Field(default=None, description="RockSim .rse with the propellant-mass column")
    position_from_nose_m: float = Field(ge=0, le=50, description="motor centroid (Table 8)")
    grain_outer_radius_m: float = Field(gt=0, le=1)
    grain_initial_inner_radius_m: float = Field(ge=0, le=1)
    grain_length_m: float = Field(gt=0, le=20)
    case_radius_m: float = Field(gt=0, le=1)
    thrust_misalignment_pitch_deg: float = Field(default=0.0, ge=-5, le=5)
    thrust_misalignment_yaw_deg: float = Field(default=0.0, ge=-5, le=5)

    @model_validator(mode="after")
    def _grain(self):
        if self.grain_initial_inner_radius_m >= self.grain_outer_radius_m:
            raise ValueError(
                f"grain_initial_inner_radius_m = {self.grain_initial_inner_radius_m} must be smaller than "
                f"grain_outer_radius_m = {self.grain_outer_radius_m}")
        return self


class VehicleCfg(_Strict):
    name: str
    materials: dict[str, MaterialCfg]
    nose: NoseCfg
    body: BodyCfg
    boattail: BoattailCfg
    fins: FinsCfg
    rail_buttons: RailButtonsCfg = RailButtonsCfg()
    components: List[ComponentCfg]
    motor: MotorCfg

    @model_validator(mode="after")
    def _consistency(self):
        for part in ("nose", "body", "boattail", "fins"):
            mat = getattr(self, part).material
            if mat not in self.materials:
                raise ValueError(f"{part}.material = {mat!r} is not in materials (accepted: {sorted(self.materials)})")
        inner_r = 0.5 * self.body.diameter_m - self.body.wall_thickness_m
        if inner_r <= 0:
            raise ValueError(f"body.wall_thickness_m = {self.body.wall_thickness_m} leaves no inner radius "
                             f"for diameter {self.body.diameter_m} m")
        length = self.nose.length_m + self.body.length_m + self.boattail.length_m
        for i, c in enumerate(self.components):
            if c.radius_m > inner_r + 1e-9:
                raise ValueError(
                    f"components[{i}] ({c.name}).radius_m = {c.radius_m} m does not fit inside the body tube: "
                    f"accepted 0 < radius_m <= {inner_r:.5f} m (inner radius)")
            if not (0 <= c.position_from_nose_m <= length):
                raise ValueError(
                    f"components[{i}] ({c.name}).position_from_nose_m = {c.position_from_nose_m} m lies outside "
                    f"the vehicle: accepted 0 to {length:.4f} m")
        f = self.fins
        if f.root_leading_edge_from_nose_m + f.root_chord_m > length + 1e-9:
            raise ValueError(
                f"fins.root_leading_edge_from_nose_m + root_chord_m = {f.root_leading_edge_from_nose_m + f.root_chord_m:.4f} m "
                f"runs past the aft end at {length:.4f} m")
        if self.nose.profile is not None:
            base = self.nose.profile.radii_m[-1]
            if abs(base - 0.5 * self.body.diameter_m) > 1e-3 * self.body.diameter_m:
                raise ValueError(f"nose.profile.radii_m ends at {base} m: accepted the body's radius, "
                                 f"{0.5 * self.body.diameter_m} m (within 0.1 % of the diameter)")
        if self.boattail.aft_diameter_m > self.body.diameter_m:
            raise ValueError(f"boattail.aft_diameter_m = {self.boattail.aft_diameter_m} m exceeds body.diameter_m = "
                             f"{self.body.diameter_m} m (a boattail narrows)")
        return self

    @property
    def length_m(self) -> float:
        return self.nose.length_m + self.body.length_m + self.boattail.length_m
