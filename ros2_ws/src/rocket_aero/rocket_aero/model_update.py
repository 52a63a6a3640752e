"""Model updating: fit one or two structural parameters to target elastic frequencies.

Parameters: ``joint_stiffness`` (the rotational stiffness of every joint in
``structure.joints``, N m/rad) and ``modulus_scale`` (a factor on every Young's modulus).
The fit runs on the logarithm of each parameter (both are positive scale-like quantities)
with scipy's bounded least squares on the relative frequency residuals f_i / f_target,i - 1
of the fully fuelled vehicle's first elastic modes (one parameter and one target: Brent's
bracketing root finder, since both parameters raise every frequency monotonically) (one bending plane: the paper's mode pairs
1/2 and 3/4 are one beam mode each).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, least_squares

from .structure import VehicleStructure

BOUNDS = {"joint_stiffness": (1e1, 1e10), "modulus_scale": (1e-3, 10.0)}
START = {"joint_stiffness": 1e5, "modulus_scale": 1.0}


@dataclass(frozen=True)
class FitResult:
    values: dict             # parameter -> fitted value
    frequencies_hz: tuple    # the fitted model's first elastic frequencies
    targets_hz: tuple
    max_rel_error: float
    evaluations: int


def frequencies(cfg, mass_model, values: dict, count: int, propellant_kg=None):
    """First `count` elastic frequencies [Hz] with the given parameter values."""
    st = VehicleStructure.from_config(cfg, mass_model, joint_stiffness=values.get("joint_stiffness"),
                          modulus_scale=values.get("modulus_scale"))
    mp = mass_model.motor.propellant_mass_kg if propellant_kg is None else propellant_kg
    f, _ = st.modes(mp, count)
    return f


def fit(cfg, mass_model, targets_hz, parameters, start=None) -> FitResult:
    """Fit `parameters` so the model's first len(targets_hz) frequencies match the targets."""
    if "joint_stiffness" in parameters and not cfg.structure.joints:
        raise ValueError("fitting joint_stiffness needs at least one joint in structure.joints")
    targets = np.asarray(targets_hz, dtype=float)
    start = {**START, **(start or {})}
    lo = np.log([BOUNDS[p][0] for p in parameters])
    hi = np.log([BOUNDS[p][1] for p in parameters])
    x0 = np.clip(np.log([start[p] for p in parameters]), lo + 1e-9, hi - 1e-9)

    def residual(x):
        vals = dict(zip(parameters, np.exp(x)))
        return frequencies(cfg, mass_model, vals, len(targets)) / targets - 1.0

    if len(parameters) == 1 and len(targets) == 1:
        # one frequency, one parameter: both parameters stiffen monotonically, so bracket the root
        r_lo, r_hi = residual(lo)[0], residual(hi)[0]
        if r_lo * r_hi > 0:
            raise ValueError(f"target {targets[0]:g} Hz is outside what {parameters[0]} can reach between "
                             f"{BOUNDS[parameters[0]][0]:g} and {BOUNDS[parameters[0]][1]:g} "
                             f"({(1 + r_lo) * targets[0]:.4g} to {(1 + r_hi) * targets[0]:.4g} Hz)")
        counter = [0]

        def f1(x):
            counter[0] += 1
            return residual(np.array([x]))[0]
        x = brentq(f1, lo[0], hi[0], xtol=1e-12, rtol=1e-12)
        sol = type("Sol", (), {"x": np.array([x]), "nfev": counter[0] + 2})()
    else:
        sol = least_squares(residual, x0, bounds=(lo, hi), x_scale=1.0, diff_step=1e-6,
                            xtol=1e-12, ftol=1e-12, gtol=1e-12)
    vals = {p: float(v) for p, v in zip(parameters, np.exp(sol.x))}
    f = frequencies(cfg, mass_model, vals, len(targets))
    return FitResult(vals, tuple(float(v) for v in f), tuple(targets.tolist()),
                     float(np.max(np.abs(f / targets - 1.0))), int(sol.nfev))


def describe(result: FitResult) -> str:
    vals = ", ".join(f"{k} = {v:.6g}" + (" N m/rad" if k == "joint_stiffness" else "") for k, v in result.values.items())
    fs = ", ".join(f"{f:.3f}" for f in result.frequencies_hz)
    ts = ", ".join(f"{f:.3f}" for f in result.targets_hz)
    return (f"{vals}: frequencies {fs} Hz against targets {ts} Hz "
            f"(max error {100 * result.max_rel_error:.3g} %, {result.evaluations} evaluations)")
