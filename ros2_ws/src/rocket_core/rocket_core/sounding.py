"""Radiosonde soundings: a text listing with named columns, checked line by line.

Format (the column names of the University of Wyoming TEXT:LIST soundings): a header
line naming the columns, optionally a units line, then one row per level, whitespace
separated; lines starting with '#' and lines of dashes are ignored. Columns:

    HGHT  height above mean sea level [m]                  required
    DRCT  wind direction, from, clockwise from north [deg]  required
    SKNT  wind speed [knot]  or  SPED  wind speed [m/s]     one of them required
    TEMP  temperature [deg C]                               optional
    PRES  pressure [hPa]                                    optional

Every row must give every named column; heights must increase strictly. When TEMP and
PRES are present they replace the model atmosphere inside the sounding's height range
(temperature linear, log pressure linear in height, density from the gas law).
"""
from __future__ import annotations

import bisect
import math
from dataclasses import dataclass
from pathlib import Path

from .config_base import read_text_file

KNOT = 0.514444
KNOWN = {"PRES", "HGHT", "TEMP", "DWPT", "RELH", "MIXR", "DRCT", "SKNT", "SPED", "THTA", "THTE", "THTV"}
LIMITS = {"HGHT": (-500.0, 60000.0), "DRCT": (0.0, 360.0), "SKNT": (0.0, 400.0), "SPED": (0.0, 200.0),
          "TEMP": (-120.0, 60.0), "PRES": (0.01, 1100.0)}


class SoundingError(ValueError):
    """A sounding that cannot be used, naming the file, line and field."""


@dataclass(frozen=True)
class Sounding:
    height_m: tuple          # above the launch site
    from_deg: tuple
    speed_mps: tuple
    temperature_k: tuple | None
    pressure_pa: tuple | None
    source: str

    def atmosphere(self, height_agl_m: float):
        """(T [K], p [Pa]) inside the sounding's range, else None."""
        if self.temperature_k is None or not (self.height_m[0] <= height_agl_m <= self.height_m[-1]):
            return None
        h = self.height_m
        i = min(bisect.bisect_right(h, height_agl_m) - 1, len(h) - 2)
        f = (height_agl_m - h[i]) / (h[i + 1] - h[i])
        t = self.temperature_k[i] + f * (self.temperature_k[i + 1] - self.temperature_k[i])
        lp = math.log(self.pressure_pa[i]) + f * (math.log(self.pressure_pa[i + 1]) - math.log(self.pressure_pa[i]))
        return t, math.exp(lp)


def read_sounding(path: str | Path, site_altitude_m: float = 0.0) -> Sounding:
    """Parse and check a sounding file; heights are returned above the launch site."""
    path = Path(path)
    if not path.is_file():
        raise SoundingError(f"{path}: sounding file not found")
    cols = None
    rows = []
    for lineno, raw in enumerate(read_text_file(path, SoundingError, "a radiosonde sounding text file "
                                                "(University of Wyoming TEXT:LIST columns)").splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("#") or set(line) <= {"-", " "}:
            continue
        parts = line.split()
        if cols is None:
            names = [p.upper() for p in parts]
            unknown = [n for n in names if n not in KNOWN]
            if unknown:
                raise SoundingError(f"{path}:{lineno}: unknown column(s) {unknown}; accepted {sorted(KNOWN)}")
            missing = [n for n in ("HGHT", "DRCT") if n not in names]
            if missing or not ({"SKNT", "SPED"} & set(names)):
                raise SoundingError(f"{path}:{lineno}: header must name HGHT, DRCT and SKNT or SPED; missing "
                                    f"{missing or ['SKNT/SPED']}")
            if ("TEMP" in names) != ("PRES" in names):
                raise SoundingError(f"{path}:{lineno}: give TEMP and PRES together (or neither)")
            cols = names
            continue
        if all(not _is_number(p) for p in parts) and len(rows) == 0:
            continue                      # the units line
        if len(parts) != len(cols):
            raise SoundingError(f"{path}:{lineno}: expected {len(cols)} fields ({' '.join(cols)}), got {len(parts)}: "
                                f"{raw.strip()!r}")
        row = {}
        for name, text in zip(cols, parts):
            try:
                v = float(text)
            except ValueError:
                raise SoundingError(f"{path}:{lineno}: field {name} = {text!r} is not a number") from None
            if not math.isfinite(v):
                raise SoundingError(f"{path}:{lineno}: field {name} = {text!r} is not finite")
            lo, hi = LIMITS.get(name, (-math.inf, math.inf))
            if not lo <= v <= hi:
                raise SoundingError(f"{path}:{lineno}: field {name} = {v:g} is impossible; accepted {lo:g} to {hi:g}")
            row[name] = v
        if rows and row["HGHT"] <= rows[-1][1]["HGHT"]:
            raise SoundingError(f"{path}:{lineno}: field HGHT = {row['HGHT']:g} m does not increase "
                                f"(previous level {rows[-1][1]['HGHT']:g} m)")
        rows.append((lineno, row))
    if cols is None or len(rows) < 2:
        raise SoundingError(f"{path}: needs a header line and at least 2 levels")
    speed = tuple(r["SPED"] if "SPED" in r else r["SKNT"] * KNOT for _, r in rows)
    temp = tuple(r["TEMP"] + 273.15 for _, r in rows) if "TEMP" in cols else None
    pres = tuple(r["PRES"] * 100.0 for _, r in rows) if "PRES" in cols else None
    return Sounding(tuple(r["HGHT"] - site_altitude_m for _, r in rows), tuple(r["DRCT"] % 360.0 for _, r in rows),
                    speed, temp, pres, str(path))


def _is_number(text: str) -> bool:
    try:
        float(text)
        return True
    except ValueError:
        return False
