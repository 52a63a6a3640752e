"""Drawing the dispersed inputs of a Monte Carlo run (the ``dispersion`` config section).

Every sampler first makes uniforms u in (0, 1), one per flight and dispersed variable,
then maps them through the variable's inverse CDF, so that the samplers differ only in
how u fills the unit cube:

* ``mc``: u of flight i and variable v comes from its own stream,
  ``SeedSequence(seed, spawn_key=(i, v))`` with v the variable's index in the catalogue
  (``config_dispersion.VARIABLES``): flight i draws the same whatever the batch, the worker
  or the other variables;
* ``lhs``: a Latin hypercube of all the run's flights (``scipy.stats.qmc.LatinHypercube``,
  ``random-cd`` optimised: the improved LHS the paper points to);
* ``sobol``: a scrambled Sobol sequence (``scipy.stats.qmc.Sobol``), best with a power of 2.

For ``lhs`` and ``sobol`` flight i is row i of the run's design: the same in any batch and
on any worker, for the same seed and number of flights.
"""
from __future__ import annotations

import warnings

import numpy as np
from scipy import stats
from scipy.stats import qmc

from rocket_core.config_dispersion import VARIABLES

ATMOSPHERE_CODES = {"us76": 0.0, "mil_hdbk_310": 1.0, "hot_day": 2.0, "cold_day": 3.0}
_TINY = 1e-15


def run_seed(cfg, seed: int | None = None) -> int:
    """The seed of a dispersed run: the one given, else ``dispersion.seed``, else ``mission.seed``."""
    if seed is not None:
        return int(seed)
    return int(cfg.dispersion.seed if cfg.dispersion.seed is not None else cfg.mission.seed)


def dispersed_names(disp) -> list:
    """The dispersed variables, in catalogue order."""
    return [k for k in VARIABLES if k in disp.variables]


def uniforms(disp, seed: int, n_flights: int, flights=None) -> np.ndarray:
    """u (len(flights) x dispersed variables) for the given flight indices of a run of n_flights."""
    names = dispersed_names(disp)
    idx = np.arange(n_flights) if flights is None else np.asarray(flights, dtype=int)
    cat = [list(VARIABLES).index(k) for k in names]
    if not names:
        return np.empty((len(idx), 0))
    if disp.sampler == "mc":
        u = np.empty((len(idx), len(names)))
        for r, i in enumerate(idx):
            for c, v in enumerate(cat):
                g = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=(int(i), v))))
                u[r, c] = g.random()
        return u
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))
    if disp.sampler == "lhs":
        design = qmc.LatinHypercube(d=len(names), optimization="random-cd", rng=rng).random(n_flights)
    else:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)     # balance properties need a power of 2
            design = qmc.Sobol(d=len(names), scramble=True, rng=rng).random(n_flights)
    return design[idx]


def transform(var, u: np.ndarray) -> np.ndarray:
    """Values of one variable from its uniforms (inverse CDF)."""
    u = np.clip(u, _TINY, 1.0 - _TINY)
    d = var.distribution
    if d == "normal":
        return var.mean + var.sigma * stats.norm.ppf(u)
    if d == "uniform":
        return var.low + (var.high - var.low) * u
    if d == "triangular":
        w = var.high - var.low
        return stats.triang.ppf(u, (var.mode - var.low) / w, loc=var.low, scale=w)
    w = np.asarray(var.weights if var.weights else [1.0] * len(var.values), float)
    k = np.minimum(np.searchsorted(np.cumsum(w) / w.sum(), u, side="right"), len(w) - 1)
    return np.array([ATMOSPHERE_CODES[var.values[j]] for j in k], float)


def draws(disp, seed: int, n_flights: int, flights=None) -> dict:
    """Named draws (the dispersed variables; the others stay nominal) of the given flights of a run."""
    u = uniforms(disp, seed, n_flights, flights)
    out = {}
    for c, name in enumerate(dispersed_names(disp)):
        out[name] = transform(disp.variables[name], u[:, c])
    return out


TURBULENCE_SEED_KEY = 1000          # spawn-key slot of the per-flight turbulence seed (after the variables)


def turbulence_seeds(seed: int, n_flights: int, flights=None) -> np.ndarray:
    """Per flight, the seed of its turbulence stream: SeedSequence(seed, spawn_key=(i, 1000)), 63 bits."""
    idx = np.arange(n_flights) if flights is None else np.asarray(flights, dtype=int)
    return np.array([int(np.random.SeedSequence(seed, spawn_key=(int(i), TURBULENCE_SEED_KEY))
                         .generate_state(1, np.uint64)[0] >> np.uint64(1)) for i in idx], dtype=np.int64)
