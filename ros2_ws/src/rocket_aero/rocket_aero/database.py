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

import bisect
from dataclasses import dataclass, field

import numpy as np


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
        self._t = {}
        for k, t in self.tables.items():
            self._t[k] = (tuple(tuple(float(v) for v in a) for a in t.axes.values()),
                          np.asarray(t.data, dtype=float).tolist())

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


def _bracket(axis, x):
    """(i, f, clamped): interval index and fraction of x on an increasing axis, clamped."""
    n = len(axis)
    if x <= axis[0]:
        return 0, 0.0, x < axis[0]
    if x >= axis[-1]:
        return n - 2, 1.0, x > axis[-1]
    i = bisect.bisect_right(axis, x) - 1
    return i, (x - axis[i]) / (axis[i + 1] - axis[i]), False


def _corner_columns(inc, a):
    """Incidence indices (j0, j1) whose values define the lookup at |a| (eq. 26 / eq. 28)."""
    if a >= inc[-1]:
        return len(inc) - 2, len(inc) - 1
    j = min(bisect.bisect_right(inc, a) - 1, len(inc) - 2)
    return j, j + 1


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

    def incidence_coefficient(self, name: str, mach: float, incidence: float, mass: float = 0.0) -> Lookup:
        """Coefficient `name` at (Mach, signed incidence [rad], mass [kg])."""
        axes, parity, _ = TABLES[name]
        ax, table = self.db._t[name]
        inc = ax[-1]
        a = abs(incidence)
        j0, j1 = _corner_columns(inc, a)
        if axes[0] == "mass":                              # eq. 27 first
            k, g, _ = _bracket(ax[0], mass)
            i, f, clamped = _bracket(ax[1], mach)
            lo, hi = table[k], table[k + 1]
            r0 = [lo[i][j0] + g * (hi[i][j0] - lo[i][j0]), lo[i][j1] + g * (hi[i][j1] - lo[i][j1])]
            r1 = [lo[i + 1][j0] + g * (hi[i + 1][j0] - lo[i + 1][j0]),
                  lo[i + 1][j1] + g * (hi[i + 1][j1] - lo[i + 1][j1])]
        else:
            i, f, clamped = _bracket(ax[0], mach)
            r0 = [table[i][j0], table[i][j1]]
            r1 = [table[i + 1][j0], table[i + 1][j1]]
        c0 = r0[0] + f * (r1[0] - r0[0])                    # eq. 25
        c1 = r0[1] + f * (r1[1] - r0[1])
        slope = (c1 - c0) / (inc[j1] - inc[j0])
        v = c0 + slope * (a - inc[j0])                      # eq. 26 inside, eq. 28 beyond
        sign = 1.0 if incidence >= 0.0 else -1.0
        if parity == "odd":
            return Lookup(sign * v, slope, clamped)
        return Lookup(v, sign * slope, clamped)

    def mach_coefficient(self, name: str, mach: float, mass: float = 0.0) -> Lookup:
        """Coefficient over Mach (and mass) only, such as the damping derivatives."""
        axes, _, _ = TABLES[name]
        ax, table = self.db._t[name]
        if axes[0] == "mass":
            k, g, _ = _bracket(ax[0], mass)
            i, f, clamped = _bracket(ax[1], mach)
            lo, hi = table[k], table[k + 1]
            v0 = lo[i] + g * (hi[i] - lo[i])
            v1 = lo[i + 1] + g * (hi[i + 1] - lo[i + 1])
        else:
            i, f, clamped = _bracket(ax[0], mach)
            v0, v1 = table[i], table[i + 1]
        return Lookup(v0 + f * (v1 - v0), 0.0, clamped)
