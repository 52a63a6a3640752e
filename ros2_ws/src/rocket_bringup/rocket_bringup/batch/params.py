"""The batch runner's parameters: built once from the same model objects the other runners use.

``BatchModel(cfg)`` builds the dynamics, aero, environment and recovery models of a
mission exactly as the in-process runner does and hands their kernel parameters (the
packed aero tables, the thrust and propellant curves, the mass sums, the wind and
parachute rows) to the compiled flight loop, so the batch path flies the same numbers
through the same functions. ``run(draws)`` flies one batch: one row of named draws
(``DRAW_COLUMNS``) per flight.
"""
from __future__ import annotations

import time

import numpy as np

from rocket_aero.model import AeroModel
from rocket_core.config_base import ConfigError
from rocket_core.jit import compiled
from rocket_core.rng import stream
from rocket_dynamics.model import DynamicsModel
from rocket_env.mil_hdbk_310 import MilHdbk310
from rocket_env.model import TURBULENCE_STREAM, EnvironmentModel
from rocket_recovery.parachute import RecoveryModel

from . import flight

# one column per dispersed quantity, in the kernel's order; launch angles are applied here
DRAW_COLUMNS = ("drag_factor", "normal_force_factor", "cg_factor", "parachute_cd_factor", "thrust_factor",
                "burn_time_factor", "dry_mass_factor", "ejection_delay_s", "wind_speed_factor",
                "wind_direction_offset_deg", "added_wind_speed_mps", "added_wind_from_deg", "atmosphere",
                "turbulence_intensity_factor", "elevation_offset_deg", "azimuth_offset_deg")
N_KERNEL_COLUMNS = 14          # the columns the flight kernel reads; the launch angles are applied here
NOMINAL = dict(zip(DRAW_COLUMNS, (1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0)))
# atmosphere column: 0 = US76, 1 = the config's MIL-HDBK-310 profile, 2 = hot day, 3 = cold day
ATMOSPHERES = ("us76", "config_mil_hdbk_310", "hot_day", "cold_day")


class BatchUnsupported(ConfigError):
    """A mission the batch path cannot fly (named), refused before any flight."""


def check_supported(cfg):
    """Refuse, naming the field, what the compiled flight loop does not model."""
    e = cfg.environment
    problems = []
    if e.sounding_file is not None:
        problems.append(f"environment.sounding_file = {e.sounding_file!r}: soundings are not in the batch path yet; "
                        "accepted: none (use environment.wind.model = table)")
    if cfg.mission.co_simulation != "coefficient_hold":
        problems.append(f"mission.co_simulation = {cfg.mission.co_simulation!r}: the batch path flies "
                        "'coefficient_hold' only")
    if cfg.mission.pad_hold_s:
        problems.append(f"mission.pad_hold_s = {cfg.mission.pad_hold_s:g}: a pad hold is for the sensor feed (the "
                        "node graph and `fly`), not in the batch path; accepted: 0 (the trajectory after ignition "
                        "is the same)")
    if not cfg.perturbation.nominal:
        problems.append("perturbation: one flight's dispersed vehicle, for the full models (`fly`, `run`, `dataset`); "
                        "the batch path disperses through the dispersion section; accepted: no perturbation")
    if problems:
        raise BatchUnsupported("mission cannot be flown by the batch runner:\n" + "\n".join("  " + p for p in problems))


def _mil310_tables(cfg):
    m = cfg.environment.mil_hdbk_310
    profiles = [MilHdbk310(m.extreme, m.frequency_percent, m.extreme_altitude_km),
                MilHdbk310("high_temperature", m.frequency_percent, m.extreme_altitude_km),
                MilHdbk310("low_temperature", m.frequency_percent, m.extreme_altitude_km)]
    n = max(len(p.z) for p in profiles)

    def pad(v):
        return list(v) + [v[-1]] * (n - len(v))
    return tuple(np.array([pad(getattr(p, k)) for p in profiles]) for k in ("z", "t", "log_rho"))


class BatchModel:
    """The kernel parameters of one mission, for flying batches of dispersed flights."""

    def __init__(self, cfg, models=None):
        check_supported(cfg)
        self.cfg = cfg
        dyn = models.dynamics if models is not None else DynamicsModel.from_config(cfg)
        aero = models.aero if models is not None else AeroModel.from_config(cfg, dyn.mass)
        env = models.environment if models is not None else EnvironmentModel.from_config(cfg)
        rec = models.recovery if models is not None else RecoveryModel(cfg.recovery)
        self.dynamics = dyn
        motor = dyn.motor
        values, index = aero.lookup.values, aero.lookup.index
        az, at, alr = _mil310_tables(cfg)
        wk, ws, wf, wh, wa, wz, hs, ns, es = env.wind.kernel_params()
        self.nominal_atmosphere = 1.0 if cfg.environment.atmosphere == "mil_hdbk_310" else 0.0
        self.common = (
            np.asarray(values, float), np.asarray(index, np.int64), float(aero.db.s_ref), float(aero.db.d_ref),
            float(aero.rel_rough), bool(aero.reynolds), float(aero.length),
            np.asarray(motor.time_s, float), np.asarray(motor.thrust_n, float),
            np.asarray(motor.propellant_time_s, float), np.asarray(motor.propellant_kg, float),
            np.asarray(dyn.mass.kernel_params(), float), tuple(float(v) for v in dyn.thrust_dir), float(dyn.nozzle_x),
            float(dyn.earth.omega), bool(dyn.earth.spherical), float(dyn.h_ground), float(dyn.dt), int(dyn.n_sub),
            float(cfg.mission.max_time_s), az, at, alr, int(wk),
            np.array([ws, wf, wh, wa, wz], float), np.asarray(hs, float), np.asarray(ns, float),
            np.asarray(es, float), np.asarray(rec.kernel_rows(), float))
        on, lengths, amps, axes, t0, h0 = env.gust.kernel_params()
        gust_p = np.array((1.0 if on else 0.0,) + lengths + amps + axes + (t0, h0), float)
        if env.turb is not None:
            w20, row, _, span, rates, _ = env.turb.kernel_params()
            turb = (True, np.array([w20, span, 1.0 if rates else 0.0]), np.asarray(row, float))
            self.turbulence_intensity = float(cfg.environment.turbulence.intensity_factor)
        else:
            turb = (False, np.zeros(3), np.zeros(12))
            self.turbulence_intensity = 1.0
        self.turbulent = turb[0]
        self.common = self.common + (gust_p,) + turb
        self.rail_length = float(dyn.rail.length)

    def nominal_draws(self, n: int = 1) -> dict:
        d = {k: np.full(n, v) for k, v in NOMINAL.items()}
        d["atmosphere"] = np.full(n, self.nominal_atmosphere)
        return d

    def kernel_inputs(self, draws: dict, n: int | None = None) -> tuple:
        """(y0, r0, axis, kernel draw matrix) of a batch of n flights from its named draws (arrays of one
        length; n defaults to it)."""
        la = self.cfg.launch
        n = len(next(iter(draws.values()))) if n is None else n
        nominal = self.nominal_draws(n)            # what a draw leaves out stays nominal
        cols = {k: np.asarray(draws.get(k, nominal[k]), float) for k in DRAW_COLUMNS}
        y0 = np.empty((n, 13))
        r0 = np.empty((n, 3))
        axis = np.empty((n, 3))
        for i in range(n):
            de, da = cols["elevation_offset_deg"][i], cols["azimuth_offset_deg"][i]
            if de == 0.0 and da == 0.0:
                rail, y = self.dynamics.rail, self.dynamics.y0
            else:
                rail, y = self.dynamics.launch(la.elevation_deg + de, (la.azimuth_deg + da) % 360.0)
            y0[i], r0[i], axis[i] = y, rail.r0, rail.axis
        d = np.stack([cols[k] for k in DRAW_COLUMNS[:N_KERNEL_COLUMNS]], axis=1)
        d[:, 4] *= np.asarray(draws.get("total_impulse_factor", np.ones(n)), float)
        d[:, 13] *= self.turbulence_intensity          # the draw multiplies the config's intensity
        bad = ~np.isin(d[:, 12], np.arange(len(ATMOSPHERES)))
        if bad.any():
            raise ConfigError(f"atmosphere draw {d[bad, 12][0]!r}: accepted codes 0..{len(ATMOSPHERES) - 1} "
                              f"({', '.join(ATMOSPHERES)})")
        return y0, r0, axis, d

    def run(self, draws: dict, python: bool = False, turbulence_seeds=None, keep=None, n=None) -> np.ndarray:
        """Fly a batch; returns one row per flight (flight.RESULTS, then the final 13-state).

        turbulence_seeds: per flight, the seed of its turbulence stream (default: mission.seed, the
        stream the other runners draw from). keep: per flight True to keep its per-step history, then
        returned as (rows, traces) with traces[i] an array (steps x flight.TRACE) or None."""
        y0, r0, axis, d = self.kernel_inputs(draws, n)
        n = len(y0)
        seeds = np.full(n, self.cfg.mission.seed, dtype=np.int64) if turbulence_seeds is None else turbulence_seeds
        rngs = [stream(int(s), TURBULENCE_STREAM) for s in seeds]
        out = flight.empty_results(n)
        rows = int(round(self.cfg.mission.max_time_s / self.cfg.mission.exchange_step_s)) + 2
        traces = None if keep is None else [np.full((rows, len(flight.TRACE)), np.nan) if k else None for k in keep]
        flight.fly_batch(flight.fly if python else compiled_batch(), y0, r0, axis, self.rail_length, d, rngs,
                         self.common, out, traces)
        if keep is None:
            return out
        steps = out[:, flight.RESULTS.index("steps")]
        return out, [tr[:int(k)] if tr is not None else None for tr, k in zip(traces, steps)]


def compiled_batch():
    """The compiled flight (numba, cached on disk; the first call in a fresh cache compiles)."""
    return compiled(flight.fly)


def warm_up(model: "BatchModel") -> float:
    """Compile (or load from the disk cache) the batch kernel by flying one nominal flight; returns the
    seconds it took (compile or cache load, plus the one flight)."""
    t0 = time.perf_counter()
    model.run(model.nominal_draws(1))
    return time.perf_counter() - t0


def results_table(out: np.ndarray) -> dict:
    """The named result columns of a batch's output rows."""
    table = {k: out[:, i] for i, k in enumerate(flight.RESULTS)}
    table["status"] = out[:, 0].astype(int)
    table["steps"] = out[:, flight.RESULTS.index("steps")].astype(int)
    table["mach_clamped_steps"] = out[:, flight.RESULTS.index("mach_clamped_steps")].astype(int)
    return table
