"""The Monte Carlo engine: batches of dispersed flights as Dask tasks.

A ``LocalCluster`` of one worker per core by default, or an existing cluster at
``scheduler``; ``workers = 0`` flies in this process without Dask. The local workers are
threads of this process (the compiled flight runs with the GIL released, so they use every
core, and the cluster starts in well under a second instead of seconds for worker
processes that import and load everything again); ``processes=True`` makes them processes.
Batches of ``batch_size`` flights are the unit of work; each worker builds the mission's
models once (cached per process) and keeps only one result row per flight. With
``until`` set, batches are submitted a few at a time and the run stops once the 95 %
confidence half-widths of the mean apogee and of the mean touchdown range, over the
flights 0..n-1 done so far, are both below ``until`` times the mean.
"""
from __future__ import annotations

import hashlib
from contextlib import contextmanager
import logging
import math
import os
import time
from dataclasses import dataclass, field

import numpy as np

from . import dispersion
from .params import BatchModel, results_table, warm_up

_MODELS: dict = {}
MIN_FLIGHTS_FOR_RULE = 30       # the stopping rule is not judged on fewer flights


def _key(cfg) -> str:
    return hashlib.sha256(cfg.model_dump_json(exclude={"dispersion"}).encode()).hexdigest()


def _model(cfg) -> BatchModel:
    """This process's BatchModel of a mission (built once per worker)."""
    key = _key(cfg)
    if key not in _MODELS:
        _MODELS.clear()
        _MODELS[key] = BatchModel(cfg)
    return _MODELS[key]


def register_model(cfg, model: BatchModel):
    """Use an already built BatchModel for this mission in this process."""
    _MODELS.clear()
    _MODELS[_key(cfg)] = model


def fly_flights(cfg, named: dict, n: int, start: int = 0, keep_traces: int = 0):
    """Fly n flights (run indices start..start+n-1) with the given named draws (a task: runs on a worker).

    Returns the result rows, or (rows, {flight index: trace}) when some of them are among the first
    keep_traces flights of the run."""
    m = _model(cfg)
    seeds = named.get("turbulence_seed")
    draws = {k: v for k, v in named.items() if k != "turbulence_seed"}
    if start >= keep_traces:
        return m.run(draws, turbulence_seeds=seeds, n=n)
    out, traces = m.run(draws, turbulence_seeds=seeds, keep=[start + j < keep_traces for j in range(n)], n=n)
    return out, {start + j: tr for j, tr in enumerate(traces) if tr is not None}


@dataclass
class MonteCarloRun:
    """The outcome of a run: the drawn inputs and results of flights 0..n-1, and how it went."""

    inputs: dict
    results: dict
    final_state: np.ndarray
    seed: int
    sampler: str
    wall_s: float
    warm_up_s: float
    stopped_by_rule: bool = False
    workers: int = 0
    meta: dict = field(default_factory=dict)
    traces: dict = field(default_factory=dict)      # flight index -> (steps x flight.TRACE), --keep-traces

    @property
    def n(self) -> int:
        return len(self.results["status"])


def _prepare(cfg) -> float:
    """On a worker: build the mission's model and load the compiled kernel (returns the seconds)."""
    return warm_up(_model(cfg))


def half_widths(apogee: np.ndarray, rng: np.ndarray) -> tuple:
    """Relative 95 % confidence half-widths of the mean apogee and the mean range."""
    out = []
    for x in (apogee, rng):
        x = x[np.isfinite(x)]
        if len(x) < 3 or np.mean(x) == 0:
            out.append(math.inf)
            continue
        out.append(1.96 * np.std(x, ddof=1) / math.sqrt(len(x)) / abs(np.mean(x)))
    return tuple(out)


def touchdown_en(results: dict, cfg) -> tuple:
    """(east, north) [m] of each touchdown from the launch site (local ENU on the WGS-84 ellipsoid)."""
    import pymap3d
    la = cfg.launch
    e, n, _ = pymap3d.geodetic2enu(results["touchdown_latitude_deg"], results["touchdown_longitude_deg"],
                                   la.altitude_m, la.latitude_deg, la.longitude_deg, la.altitude_m)
    return np.asarray(e, float), np.asarray(n, float)


def touchdown_range(results: dict, cfg) -> np.ndarray:
    """Horizontal distance [m] of each touchdown from the launch site."""
    return np.hypot(*touchdown_en(results, cfg))


@contextmanager
def dask_client(workers: int | None, scheduler: str | None = None, processes: bool = False):
    """(client, workers) of an existing Dask scheduler (tcp://HOST:PORT), or of a local cluster of `workers`
    single-threaded workers (default: one per core; processes, or threads of this process), closed after."""
    from dask.distributed import Client, LocalCluster
    cluster = None
    if scheduler is None:
        n_workers = workers or os.cpu_count() or 1
        env = {} if not processes else {"env": {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
                                                 "MKL_NUM_THREADS": "1"}}
        cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=processes,
                               dashboard_address=None, scheduler_kwargs={"dashboard": False},
                               silence_logs=logging.ERROR, **env)
        client = Client(cluster)
    else:
        client = Client(scheduler)
        n_workers = len(client.scheduler_info().get("workers", {}))
    try:
        yield client, n_workers
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def run_monte_carlo(cfg, flights: int | None = None, sampler: str | None = None, workers: int | None = None,
                    scheduler: str | None = None, seed: int | None = None, until: float | None = None,
                    batch_size: int | None = None, progress: bool = True, keep_traces: int = 0,
                    processes: bool = False) -> MonteCarloRun:
    """Fly a dispersed Monte Carlo run of a mission; see the module docstring."""
    disp = cfg.dispersion
    if sampler is not None:
        disp = disp.model_copy(update={"sampler": sampler})
    n_total = int(flights if flights is not None else disp.flights)
    if n_total < 1:
        raise ValueError(f"--flights {n_total}: accepted an integer >= 1")
    if batch_size:
        bs = int(batch_size)
    else:   # at most dispersion.batch_size, and at least 4 tasks per worker so that the workers finish together
        w = workers if workers else (os.cpu_count() or 1)
        bs = max(1, min(disp.batch_size, math.ceil(n_total / (4 * w))))
    cfg = cfg.model_copy(update={"dispersion": disp})
    seed = dispersion.run_seed(cfg, seed)
    model = _model(cfg)
    t_warm = warm_up(model)
    t0 = time.perf_counter()
    named_all = dispersion.draws(disp, seed, n_total)
    if model.turbulent:
        named_all["turbulence_seed"] = dispersion.turbulence_seeds(seed, n_total)
    starts = list(range(0, n_total, bs))

    def named_of(s):
        return {k: v[s:s + bs] for k, v in named_all.items()}

    outs: dict = {}
    traces: dict = {}
    stopped = False

    def take(s, result):
        if isinstance(result, tuple):
            result, tr = result
            traces.update(tr)
        outs[s] = result
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=n_total, unit="flight", desc="Monte Carlo", smoothing=0.1)

    def prefix_done() -> int:
        n = 0
        for s in starts:
            if s not in outs:
                break
            n = s + len(outs[s])
        return n

    def rule_met() -> bool:
        n = prefix_done()
        if until is None or n < MIN_FLIGHTS_FOR_RULE:
            return False
        res = results_table(np.concatenate([outs[s] for s in starts if s < n]))
        ok = res["status"] == 0
        hw = half_widths(res["apogee_m"][ok], touchdown_range(res, cfg)[ok])
        return max(hw) <= until

    n_workers = 0
    start_s = 0.0
    if workers == 0 and scheduler is None:
        for s in starts:
            take(s, fly_flights(cfg, named_of(s), min(bs, n_total - s), s, keep_traces))
            if bar is not None:
                bar.update(len(outs[s]))
            if rule_met():
                stopped = True
                break
    else:
        from dask.distributed import as_completed
        t_start = time.perf_counter()
        with dask_client(workers, scheduler, processes) as (client, n_workers):
            cfg_f = client.scatter(cfg, broadcast=True)
            if scheduler is not None or processes:      # (worker threads share this process's warm model)
                client.run(_prepare, cfg)        # every worker imports, builds and loads the kernel now
            start_s = time.perf_counter() - t_start
            t0 += start_s                         # the one-off start is reported on its own, as the warm-up
            in_flight = max(2, 2 * max(n_workers, 1)) if until is not None else len(starts)
            queue = list(starts)
            futures = {}

            def submit_next():
                s = queue.pop(0)
                f = client.submit(fly_flights, cfg_f, named_of(s), min(bs, n_total - s), s, keep_traces, pure=False)
                futures[f] = s

            for _ in range(min(in_flight, len(queue))):
                submit_next()
            ac = as_completed(list(futures))
            for f in ac:
                s = futures.pop(f)
                take(s, f.result())
                if bar is not None:
                    bar.update(len(outs[s]))
                if rule_met():
                    stopped = True
                    for g in list(futures):
                        g.cancel()
                    break
                if queue:
                    submit_next()
                    ac.add(list(futures)[-1])
    if bar is not None:
        bar.close()
    n = prefix_done()
    out = np.concatenate([outs[s] for s in starts if s < n])
    inputs = {k: v[:n] for k, v in named_all.items()}
    return MonteCarloRun(inputs=inputs, results=results_table(out), final_state=out[:, -13:], seed=seed,
                         sampler=disp.sampler, wall_s=time.perf_counter() - t0, warm_up_s=t_warm,
                         stopped_by_rule=stopped, workers=n_workers, traces={i: t for i, t in traces.items() if i < n},
                         meta={"flights_requested": n_total, "batch_size": bs, "cluster_start_s": start_s,
                               "variables": {k: disp.variables[k].model_dump(exclude_none=True)
                                             for k in dispersion.dispersed_names(disp)}})
