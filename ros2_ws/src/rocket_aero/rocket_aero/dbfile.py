"""The aero database file: YAML with named axes and units, one table per coefficient.

    format: rocket-twin-aero-db/1
    reference: {area_m2: 0.0134782, length_m: 0.131}
    cg_by_mass: {mass_kg: [...], cg_from_nose_m: [...]}        # optional, informative
    coefficients:
      cn:                                                      # any subset of TABLES
        description: normal force against angle of attack
        axes:                                                  # data dimensions follow this order
          mach: [0.3, 0.5, ...]                                # Mach number
          incidence_deg: [0.0, 1.2, 2.4]                       # or incidence_rad
        data: [[...], ...]                                     # one row per Mach, one column per incidence
      cm:
        axes: {mass_kg: [...], mach: [...], incidence_deg: [...]}
        data: [[[...]]]                                        # [mass][mach][incidence]

A complete file can serve as ``aero.database``; any file (for example exported from a CFD
run) listed in ``aero.override_files`` replaces the coefficients it holds, one by one.
Everything is checked on load; an error names the file, the coefficient and the axis.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import yaml

from rocket_core.config import read_yaml

from .database import TABLES, AeroDatabase, AeroDatabaseError, Table

FORMAT = "rocket-twin-aero-db/1"
FILE_AXES = {"mach": ("mach", 1.0), "incidence_rad": ("incidence", 1.0), "incidence_deg": ("incidence", math.pi / 180),
             "mass_kg": ("mass", 1.0)}


def load_tables(path: str | Path):
    """(s_ref, d_ref, {name: Table}, cg_by_mass) from a database file, every table checked."""
    path = Path(path)
    src = str(path)
    doc = read_yaml(path, AeroDatabaseError)
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise AeroDatabaseError(f"{src}: 'format' must be {FORMAT!r}")
    ref = doc.get("reference") or {}
    try:
        s_ref, d_ref = float(ref["area_m2"]), float(ref["length_m"])
    except (KeyError, TypeError, ValueError):
        raise AeroDatabaseError(f"{src}: 'reference' needs area_m2 and length_m numbers") from None
    if not (s_ref > 0 and d_ref > 0):
        raise AeroDatabaseError(f"{src}: reference area and length must be > 0")
    coefs = doc.get("coefficients")
    if not isinstance(coefs, dict) or not coefs:
        raise AeroDatabaseError(f"{src}: 'coefficients' must map names to tables; accepted names {sorted(TABLES)}")
    tables = {}
    for name, spec in coefs.items():
        if name not in TABLES:
            raise AeroDatabaseError(f"{src}: unknown coefficient '{name}'; accepted {sorted(TABLES)}")
        where = f"{src}: coefficient '{name}'"
        if not isinstance(spec, dict) or "axes" not in spec or "data" not in spec:
            raise AeroDatabaseError(f"{where}: needs 'axes' and 'data'")
        if not isinstance(spec["axes"], dict):
            raise AeroDatabaseError(f"{where}: 'axes' is a {type(spec['axes']).__name__}; accepted a mapping of axis "
                                    f"name to its values, e.g. axes: {{mach: [...], incidence_deg: [...]}}")
        axes = {}
        for key, values in spec["axes"].items():
            if key not in FILE_AXES:
                raise AeroDatabaseError(f"{where}: unknown axis '{key}'; accepted {sorted(FILE_AXES)}")
            ax_name, scale = FILE_AXES[key]
            try:
                arr = np.asarray(values, dtype=float) * scale
            except (TypeError, ValueError):
                raise AeroDatabaseError(f"{where}: axis '{key}' must be a list of numbers") from None
            axes[ax_name] = arr
        try:
            data = np.asarray(spec["data"], dtype=float)
        except (TypeError, ValueError):
            raise AeroDatabaseError(f"{where}: data must be a rectangular array of numbers") from None
        want = TABLES[name][0]
        if set(axes) == set(want) and tuple(axes) != want:
            # the file may list the axes in another order: data follows the file's order
            if data.ndim != len(axes):
                raise AeroDatabaseError(f"{where}: data has {data.ndim} dimensions for {len(axes)} axes")
            order = list(axes)
            data = np.transpose(data, [order.index(a) for a in want])
            axes = {a: axes[a] for a in want}
        t = Table(name, axes, data, src)
        t.validate()
        tables[name] = t
    cg = doc.get("cg_by_mass") or {}
    return s_ref, d_ref, tables, (tuple(cg.get("mass_kg", ())), tuple(cg.get("cg_from_nose_m", ())))


def load_database(path: str | Path) -> AeroDatabase:
    """A complete database from one file."""
    s_ref, d_ref, tables, cg = load_tables(path)
    return AeroDatabase(s_ref, d_ref, tables, cg, {"source": str(path)})


def apply_overrides(db: AeroDatabase, paths) -> AeroDatabase:
    """`db` with the coefficients of each override file replacing its own."""
    for p in paths:
        s_ref, d_ref, tables, _ = load_tables(p)
        partial = AeroDatabase.__new__(AeroDatabase)
        partial.s_ref, partial.d_ref, partial.tables, partial.meta = s_ref, d_ref, tables, {"source": str(p)}
        db = db.replaced(partial)
    return db


def save_database(db: AeroDatabase, path: str | Path, vehicle: str = "") -> Path:
    """Write `db` in the documented format (incidence in degrees, for readability)."""
    coefs = {}
    for name, t in db.tables.items():
        axes = {}
        for ax_name, values in t.axes.items():
            if ax_name == "incidence":
                axes["incidence_deg"] = [round(float(v) * 180 / math.pi, 12) for v in values]
            else:
                axes[{"mach": "mach", "mass": "mass_kg"}[ax_name]] = [float(v) for v in values]
        coefs[name] = {"description": TABLES[name][2], "axes": axes, "data": np.asarray(t.data).tolist()}
    doc = {"format": FORMAT, "vehicle": vehicle,
           "reference": {"area_m2": float(db.s_ref), "length_m": float(db.d_ref)},
           "cg_by_mass": {"mass_kg": [float(v) for v in db.cg_by_mass[0]],
                          "cg_from_nose_m": [float(v) for v in db.cg_by_mass[1]]},
           "coefficients": coefs}
    path = Path(path)
    path.write_text(yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=140))
    return path
