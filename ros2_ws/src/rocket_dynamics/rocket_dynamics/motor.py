"""Solid motor: RASP .eng thrust curve and RockSim .rse propellant-mass column.

The .eng header gives total and propellant mass; the .rse ``m`` column gives the
propellant mass [g] against time. Where no .rse is given the propellant mass follows the
burnt impulse fraction (the usual RASP assumption).
"""
from __future__ import annotations

import math

import xml.etree.ElementTree as ET
from dataclasses import dataclass, replace
from pathlib import Path

from rocket_core.config_base import read_text_file
from rocket_core.interp import interp_hold, interp_or_zero


class MotorFileError(ValueError):
    """A motor file that cannot be read, naming the file and line."""


@dataclass(frozen=True)
class ThrustCurve:
    """Piecewise-linear thrust and propellant mass against time since ignition."""

    designation: str
    time_s: tuple
    thrust_n: tuple
    propellant_time_s: tuple
    propellant_kg: tuple
    total_mass_kg: float
    propellant_mass_kg: float

    @property
    def hardware_mass_kg(self) -> float:
        return self.total_mass_kg - self.propellant_mass_kg

    @property
    def burn_time_s(self) -> float:
        return self.time_s[-1]

    def thrust(self, t: float) -> float:
        """Thrust [N] at time t [s] after ignition (0 before and after the curve)."""
        return interp_or_zero(self.time_s, self.thrust_n, t)

    def propellant(self, t: float) -> float:
        """Propellant mass [kg] left at time t [s]."""
        return interp_hold(self.propellant_time_s, self.propellant_kg, t)

    def perturbed(self, thrust_factor=1.0, total_impulse_factor=1.0, burn_time_factor=1.0) -> "ThrustCurve":
        """The curve of a dispersed motor: the thrust times ``thrust_factor * total_impulse_factor``, and
        stretched in time by ``burn_time_factor`` at the same impulse (thrust divided by it); the propellant is
        burnt over the stretched time. All factors 1: this curve."""
        fb, ff = burn_time_factor, thrust_factor * total_impulse_factor / burn_time_factor
        if fb == 1.0 and ff == 1.0:
            return self
        return replace(self, time_s=tuple(t * fb for t in self.time_s), thrust_n=tuple(f * ff for f in self.thrust_n),
                       propellant_time_s=tuple(t * fb for t in self.propellant_time_s))

    def total_impulse(self) -> float:
        """Trapezoidal total impulse [N s]."""
        t, f = self.time_s, self.thrust_n
        return sum(0.5 * (f[i] + f[i + 1]) * (t[i + 1] - t[i]) for i in range(len(t) - 1))


def read_eng(path: str | Path) -> tuple:
    """Parse a RASP .eng file -> (designation, total_kg, propellant_kg, times, thrusts).

    A (0, 0) point is prepended when the curve does not start at t = 0, as RASP readers do.
    """
    path = Path(path)
    header = None
    times, thrusts = [], []
    text = read_text_file(path, MotorFileError, "a RASP .eng text file")
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.split(";")[0].strip()
        if not line:
            continue
        parts = line.split()
        if header is None:
            if len(parts) < 7:
                raise MotorFileError(f"{path}:{lineno}: RASP header needs 7 fields "
                                     f"(name diameter length delays propellant_kg total_kg maker), got {len(parts)}")
            try:
                header = (parts[0], float(parts[4]), float(parts[5]))
            except ValueError:
                raise MotorFileError(f"{path}:{lineno}: propellant and total mass must be numbers: {raw!r}") from None
            continue
        if len(parts) != 2:
            raise MotorFileError(f"{path}:{lineno}: a data line needs 'time thrust', got {raw!r}")
        try:
            t, f = float(parts[0]), float(parts[1])
        except ValueError:
            raise MotorFileError(f"{path}:{lineno}: time and thrust must be numbers, got {raw!r}") from None
        if not (math.isfinite(t) and math.isfinite(f)):
            raise MotorFileError(f"{path}:{lineno}: time and thrust must be finite numbers, got {raw!r}")
        if times and t <= times[-1]:
            raise MotorFileError(f"{path}:{lineno}: time {t} does not increase (previous {times[-1]})")
        if f < 0:
            raise MotorFileError(f"{path}:{lineno}: negative thrust {f}")
        times.append(t)
        thrusts.append(f)
    if header is None or len(times) < 2:
        raise MotorFileError(f"{path}: no RASP header or fewer than 2 data points")
    if times[0] > 0:
        times.insert(0, 0.0)
        thrusts.insert(0, 0.0)
    if max(thrusts) <= 0.0:
        raise MotorFileError(f"{path}: the thrust is zero at every point; accepted: a curve with thrust > 0")
    name, prop_kg, total_kg = header
    if not (0 < prop_kg < total_kg):
        raise MotorFileError(f"{path}: header masses must satisfy 0 < propellant ({prop_kg}) < total ({total_kg}) kg")
    return name, total_kg, prop_kg, tuple(times), tuple(thrusts)


def read_rse_propellant(path: str | Path) -> tuple:
    """Parse a RockSim .rse file -> (times [s], propellant masses [kg])."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise MotorFileError(f"{path}: not valid XML: {exc}") from None
    pts = root.findall(".//eng-data")
    if len(pts) < 2:
        raise MotorFileError(f"{path}: fewer than 2 <eng-data> points")
    missing = [i for i, p in enumerate(pts) if p.get("t") is None or p.get("m") is None]
    if missing:
        raise MotorFileError(f"{path}: <eng-data> point {missing[0] + 1} has no "
                             f"{'t' if pts[missing[0]].get('t') is None else 'm'} attribute; accepted: t (s) and m "
                             f"(propellant mass, g) on every point")
    try:
        times = tuple(float(p.get("t")) for p in pts)
        mass = tuple(float(p.get("m")) / 1000.0 for p in pts)
    except ValueError as exc:
        raise MotorFileError(f"{path}: <eng-data> t and m must be numbers ({exc})") from None
    if not all(math.isfinite(v) for v in times + mass):
        raise MotorFileError(f"{path}: <eng-data> t and m must be finite numbers")
    if any(v < 0.0 for v in mass):
        raise MotorFileError(f"{path}: <eng-data> propellant mass m must be >= 0, got {min(mass) * 1000.0:g} g")
    if any(b <= a for a, b in zip(times, times[1:])):
        raise MotorFileError(f"{path}: <eng-data> times must increase")
    return times, mass


def load_motor(eng_path, rse_path=None) -> ThrustCurve:
    """Build a :class:`ThrustCurve` from a .eng file and, if given, the .rse mass column."""
    name, total, prop, times, thrusts = read_eng(eng_path)
    if rse_path is not None:
        pt, pm = read_rse_propellant(rse_path)
        if abs(pm[0] - prop) > 1e-3 * prop:
            raise MotorFileError(f"{rse_path}: initial propellant {pm[0]} kg differs from the .eng header {prop} kg")
    else:
        # propellant burnt in proportion to impulse
        cum = [0.0]
        for i in range(len(times) - 1):
            cum.append(cum[-1] + 0.5 * (thrusts[i] + thrusts[i + 1]) * (times[i + 1] - times[i]))
        pt = times
        pm = tuple(prop * (1.0 - c / cum[-1]) for c in cum)
    return ThrustCurve(name, times, thrusts, tuple(pt), tuple(pm), total, prop)
