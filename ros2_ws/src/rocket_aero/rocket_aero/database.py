"""Aerodynamic coefficient database and the paper's lookup (eqs 24 to 28).

Axes: Mach, incidence (alpha for pitch tables, beta for yaw tables, the same grid;
non-negative, negative incidence by symmetry) and vehicle mass (moment tables, one per
CG position). Lookup order as the paper: moments first across mass (eq. 27), then
Mach (eq. 25), then incidence (eq. 26). Past the largest incidence the coefficient is
extrapolated linearly with the slope of the last interval (eq. 28). Mach and mass are
never extrapolated: they clamp at the table bounds and the lookup says so.
"""
from __future__ import annotations

import bisect
from dataclasses import dataclass

import numpy as np


class AeroDatabaseError(ValueError):
    """A database that cannot be used, naming the coefficient and axis."""


# name -> (axes, parity in incidence: 'odd' or 'even' or None)
TABLES = {
    "ca_off": (("mach", "incidence"), "even"),
    "ca_on": (("mach", "incidence"), "even"),
    "cn": (("mach", "incidence"), "odd"),
    "cy": (("mach", "incidence"), "odd"),
    "cm": (("mass", "mach", "incidence"), "odd"),
    "cn_yaw": (("mass", "mach", "incidence"), "odd"),
    "cmq": (("mass", "mach"), None),
    "cnr": (("mass", "mach"), None),
    "clp": (("mach",), None),
    "cl_cant": (("mach",), None),
}


@dataclass
class AeroDatabase:
    """Coefficient tables over (mass, Mach, incidence); see ``TABLES`` for each shape."""

    s_ref: float
    d_ref: float
    mach: np.ndarray
    incidence: np.ndarray      # rad, starts at 0
    mass: np.ndarray           # kg, increasing
    cg: np.ndarray             # m from the nose, CG at each mass (informative)
    tables: dict

    def __post_init__(self):
        self.validate("<in memory>")
        self._mach = tuple(float(v) for v in self.mach)
        self._inc = tuple(float(v) for v in self.incidence)
        self._mass = tuple(float(v) for v in self.mass)
        self._t = {k: np.asarray(v, dtype=float).tolist() for k, v in self.tables.items()}

    def validate(self, source: str):
        axes = {"mach": self.mach, "incidence": self.incidence, "mass": self.mass}
        for name, ax in axes.items():
            ax = np.asarray(ax, dtype=float)
            if ax.ndim != 1 or ax.size < 2:
                raise AeroDatabaseError(f"{source}: axis '{name}' needs at least 2 values")
            if not np.all(np.isfinite(ax)):
                raise AeroDatabaseError(f"{source}: axis '{name}' holds a non-finite value")
            if np.any(np.diff(ax) <= 0):
                raise AeroDatabaseError(f"{source}: axis '{name}' must increase strictly")
        if float(self.incidence[0]) != 0.0:
            raise AeroDatabaseError(f"{source}: axis 'incidence' must start at 0")
        for key, (ax_names, _) in TABLES.items():
            if key not in self.tables:
                raise AeroDatabaseError(f"{source}: coefficient '{key}' is missing")
            arr = np.asarray(self.tables[key], dtype=float)
            shape = tuple(len(axes[a]) for a in ax_names)
            if arr.shape != shape:
                raise AeroDatabaseError(f"{source}: coefficient '{key}' has shape {arr.shape}, expected {shape} "
                                        f"over axes {ax_names}")
            if not np.all(np.isfinite(arr)):
                raise AeroDatabaseError(f"{source}: coefficient '{key}' holds a non-finite value")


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
        axes, parity = TABLES[name]
        table = self.db._t[name]
        inc = self.db._inc
        a = abs(incidence)
        j0, j1 = _corner_columns(inc, a)
        i, f, clamped = _bracket(self.db._mach, mach)
        if axes[0] == "mass":                              # eq. 27 first
            k, g, _ = _bracket(self.db._mass, mass)
            lo, hi = table[k], table[k + 1]
            r0 = [lo[i][j0] + g * (hi[i][j0] - lo[i][j0]), lo[i][j1] + g * (hi[i][j1] - lo[i][j1])]
            r1 = [lo[i + 1][j0] + g * (hi[i + 1][j0] - lo[i + 1][j0]),
                  lo[i + 1][j1] + g * (hi[i + 1][j1] - lo[i + 1][j1])]
        else:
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
        axes, _ = TABLES[name]
        table = self.db._t[name]
        i, f, clamped = _bracket(self.db._mach, mach)
        if axes[0] == "mass":
            k, g, _ = _bracket(self.db._mass, mass)
            lo, hi = table[k], table[k + 1]
            v0 = lo[i] + g * (hi[i] - lo[i])
            v1 = lo[i + 1] + g * (hi[i + 1] - lo[i + 1])
        else:
            v0, v1 = table[i], table[i + 1]
        return Lookup(v0 + f * (v1 - v0), 0.0, clamped)
