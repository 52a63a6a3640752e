"""Aerodynamic coefficient database and the paper's lookup (eqs 24 to 28).

Each coefficient is a :class:`Table` over named axes of its own (so a user's CFD table may
use other Mach points than the generated ones): Mach, incidence (alpha for the pitch
tables, beta for the yaw tables; non-negative, negative incidence by symmetry) and vehicle
mass (moment and damping tables, one CG per mass). Lookup order as the paper: moments
first across mass (eq. 27), then Mach (eq. 25), then incidence (eq. 26). Past the largest
incidence the coefficient is extrapolated linearly with the slope of the last interval
(eq. 28). Mach and mass are never extrapolated: they clamp at the table bounds and the
lookup says so.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from rocket_core.interp import bracket_in, search_in
from rocket_core.jit import kernel


class AeroDatabaseError(ValueError):
    """A database that cannot be used, naming the file, the coefficient and the axis."""


# name -> (axes, parity in incidence: 'odd' or 'even' or None, meaning)
TABLES = {
    "ca_off": (("mach", "incidence"), "even", "axial force, motor off (base drag on the whole base)"),
    "ca_on": (("mach", "incidence"), "even", "axial force, motor thrusting"),
    "cn": (("mach", "incidence"), "odd", "normal force against angle of attack"),
    "cy": (("mach", "incidence"), "odd", "side force against sideslip"),
    "cm": (("mass", "mach", "incidence"), "odd", "pitching moment about the CG against angle of attack"),
    "cn_yaw": (("mass", "mach", "incidence"), "odd", "yawing moment about the CG against sideslip"),
    "cmq": (("mass", "mach"), None, "pitch damping, per unit q d / 2V"),
    "cnr": (("mass", "mach"), None, "yaw damping, per unit r d / 2V"),
    "clp": (("mach",), None, "roll damping, per unit p d / 2V"),
    "cl_cant": (("mach",), None, "rolling moment from fin cant"),
    "ca_friction": (("mach",), None, "skin-friction part of C_A at the reference Reynolds number (optional)"),
    "cf_ref": (("mach",), None, "flat-plate skin-friction coefficient at the reference Reynolds number (optional)"),
}
OPTIONAL = {"ca_friction", "cf_ref"}     # present: C_A follows the flight's Reynolds number
AXIS_UNITS = {"mach": "-", "incidence": "rad", "mass": "kg"}


@dataclass
class Table:
    """One coefficient over its named axes; ``data`` has one dimension per axis, in order."""

    name: str
    axes: dict                 # axis name -> 1-D array, in TABLES order
    data: np.ndarray
    source: str = "<in memory>"

    def validate(self):
        want, _, _ = TABLES[self.name]
        where = f"{self.source}: coefficient '{self.name}'"
        if tuple(self.axes) != want:
            raise AeroDatabaseError(f"{where}: axes {tuple(self.axes)}, expected {want}")
        for ax_name, ax in self.axes.items():
            ax = np.asarray(ax, dtype=float)
            if ax.ndim != 1 or ax.size < 2:
                raise AeroDatabaseError(f"{where}: axis '{ax_name}' needs at least 2 values")
            if not np.all(np.isfinite(ax)):
                raise AeroDatabaseError(f"{where}: axis '{ax_name}' holds a non-finite value")
            if np.any(np.diff(ax) <= 0):
                raise AeroDatabaseError(f"{where}: axis '{ax_name}' must increase strictly")
        if "incidence" in self.axes and float(self.axes["incidence"][0]) != 0.0:
            raise AeroDatabaseError(f"{where}: axis 'incidence' must start at 0 (negative values follow by symmetry)")
        data = np.asarray(self.data, dtype=float)
        shape = tuple(len(a) for a in self.axes.values())
        if data.shape != shape:
            raise AeroDatabaseError(f"{where}: data has shape {data.shape}, expected {shape} over axes {want}")
        if not np.all(np.isfinite(data)):
            raise AeroDatabaseError(f"{where}: data holds a non-finite value")


@dataclass
class AeroDatabase:
    """All coefficient tables of a vehicle, with the reference area and length."""

    s_ref: float
    d_ref: float
    tables: dict
    cg_by_mass: tuple = ((), ())          # (masses [kg], CG from the nose [m]) of the generator
    meta: dict = field(default_factory=dict)

    def __post_init__(self):
        for key in TABLES:
            if key not in self.tables and key not in OPTIONAL:
                raise AeroDatabaseError(f"{self.meta.get('source', '<in memory>')}: coefficient '{key}' is missing")
        for t in self.tables.values():
            t.validate()
        self.packed = pack_tables(self.tables)

    @classmethod
    def from_grid(cls, s_ref, d_ref, mach, incidence, mass, cg, tables: dict, source="<in memory>"):
        """Database whose tables share one (mass, Mach, incidence) grid."""
        grid = {"mach": np.asarray(mach, float), "incidence": np.asarray(incidence, float),
                "mass": np.asarray(mass, float)}
        out = {}
        for k, data in tables.items():
            axes = {a: grid[a] for a in TABLES[k][0]}
            out[k] = Table(k, axes, np.asarray(data, dtype=float), source)
        return cls(s_ref, d_ref, out, (tuple(mass), tuple(cg)), {"source": source})

    def replaced(self, other: "AeroDatabase") -> "AeroDatabase":
        """This database with every coefficient present in `other` replaced by other's table."""
        for name in ("s_ref", "d_ref"):
            if abs(getattr(self, name) - getattr(other, name)) > 1e-9 * max(1.0, getattr(self, name)):
                raise AeroDatabaseError(f"{other.meta.get('source')}: reference {name} {getattr(other, name)} differs "
                                        f"from the database's {getattr(self, name)}; coefficients would not compare")
        tables = dict(self.tables)
        tables.update(other.tables)
        return AeroDatabase(self.s_ref, self.d_ref, tables, self.cg_by_mass,
                            {**self.meta, "replaced": sorted(other.tables)})


TABLE_IDS = {name: i for i, name in enumerate(TABLES)}


def pack_tables(tables: dict) -> tuple:
    """(values, index): every table's axes and data in one flat tuple of floats, and per table id
    (TABLE_IDS) the row (mass offset, n mass, Mach offset, n Mach, incidence offset, n incidence,
    data offset, odd parity); n = 0 for an axis the table does not have or a table that is absent.
    The lookup kernels read only these two, so one flight (tuples) and a compiled batch (arrays)
    run the same code."""
    values, index = [], []
    for name, (axes, parity, _) in TABLES.items():
        row = [0, 0, 0, 0, 0, 0, 0, 1 if parity == "odd" else 0]
        t = tables.get(name)
        if t is not None:
            for slot, ax_name in ((0, "mass"), (2, "mach"), (4, "incidence")):
                if ax_name in t.axes:
                    ax = [float(v) for v in t.axes[ax_name]]
                    row[slot], row[slot + 1] = len(values), len(ax)
                    values.extend(ax)
            row[6] = len(values)
            values.extend(float(v) for v in np.asarray(t.data, dtype=float).ravel())
        index.append(tuple(row))
    return tuple(values), tuple(index)


@kernel
def table_incidence(values, index, tid, mach, incidence, mass):
    """(value, slope d/d signed incidence [1/rad], Mach clamped) of table tid at (Mach, incidence, mass):
    across mass first (eq. 27), then Mach (eq. 25), then incidence (eq. 26; eq. 28 beyond the last)."""
    row = index[tid]
    mo, nm, ao, na, io, ni, do, odd = row[0], row[1], row[2], row[3], row[4], row[5], row[6], row[7]
    a = abs(incidence)
    if a >= values[io + ni - 1]:
        j0, j1 = ni - 2, ni - 1
    else:
        j0 = min(search_in(values, io, ni, a), ni - 2)
        j1 = j0 + 1
    i, f, clamped = bracket_in(values, ao, na, mach)
    if nm > 0:
        k, g, _ = bracket_in(values, mo, nm, mass)
        lo, hi = do + k * na * ni, do + (k + 1) * na * ni
        r00 = values[lo + i * ni + j0] + g * (values[hi + i * ni + j0] - values[lo + i * ni + j0])
        r01 = values[lo + i * ni + j1] + g * (values[hi + i * ni + j1] - values[lo + i * ni + j1])
        r10 = values[lo + (i + 1) * ni + j0] + g * (values[hi + (i + 1) * ni + j0] - values[lo + (i + 1) * ni + j0])
        r11 = values[lo + (i + 1) * ni + j1] + g * (values[hi + (i + 1) * ni + j1] - values[lo + (i + 1) * ni + j1])
    else:
        r00, r01 = values[do + i * ni + j0], values[do + i * ni + j1]
        r10, r11 = values[do + (i + 1) * ni + j0], values[do + (i + 1) * ni + j1]
    c0 = r00 + f * (r10 - r00)                          # eq. 25
    c1 = r01 + f * (r11 - r01)
    slope = (c1 - c0) / (values[io + j1] - values[io + j0])
    v = c0 + slope * (a - values[io + j0])              # eq. 26 inside, eq. 28 beyond
    sign = 1.0 if incidence >= 0.0 else -1.0
    if odd:
        return sign * v, slope, clamped
    return v, sign * slope, clamped


@kernel
def table_mach(values, index, tid, mach, mass):
    """(value, 0, Mach clamped) of a table over Mach (and mass) only, such as the damping derivatives."""
    row = index[tid]
    mo, nm, ao, na, do = row[0], row[1], row[2], row[3], row[6]
    i, f, clamped = bracket_in(values, ao, na, mach)
    if nm > 0:
        k, g, _ = bracket_in(values, mo, nm, mass)
        lo, hi = do + k * na, do + (k + 1) * na
        v0 = values[lo + i] + g * (values[hi + i] - values[lo + i])
        v1 = values[lo + i + 1] + g * (values[hi + i + 1] - values[lo + i + 1])
    else:
        v0, v1 = values[do + i], values[do + i + 1]
    return v0 + f * (v1 - v0), 0.0, clamped


@dataclass(frozen=True)
class Lookup:
    value: float
    slope: float          # d value / d signed incidence [1/rad]
    mach_clamped: bool


class CoefficientLookup:
    """Scalar lookups into an :class:`AeroDatabase` (the runtime hot path).

    Interpolation is linear in each axis, so interpolating first across mass (eq. 27),
    then Mach (eq. 25), then incidence (eq. 26) gives the same value whether whole
    tables or only the two incidence columns that the result depends on are
    interpolated; only those are, for speed.
    """

    def __init__(self, db: AeroDatabase):
        self.db = db
        self.values, self.index = db.packed

    def incidence_coefficient(self, name: str, mach: float, incidence: float, mass: float = 0.0) -> Lookup:
        """Coefficient `name` at (Mach, signed incidence [rad], mass [kg])."""
        return Lookup(*table_incidence(self.values, self.index, TABLE_IDS[name], mach, incidence, mass))

    def mach_coefficient(self, name: str, mach: float, mass: float = 0.0) -> Lookup:
        """Coefficient over Mach (and mass) only, such as the damping derivatives."""
        return Lookup(*table_mach(self.values, self.index, TABLE_IDS[name], mach, mass))
