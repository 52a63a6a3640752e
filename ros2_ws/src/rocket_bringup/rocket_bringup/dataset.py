"""Sensor datasets over dispersed flights: ``rocket-twin dataset --flights N``.

Flight i draws its inputs as the Monte Carlo's flight i does (``batch.dispersion``: the same sampler,
seed and catalogue; with the ``mc`` sampler flight i is the same whatever N, the batch or the worker, with
``lhs`` or ``sobol`` it is row i of the design of first + N flights), and is flown by the
full models in process (``inprocess.run_inprocess``, the stage table the node graph runs), with the
virtual sensors and the navigation filter. Its drawn inputs become a mission config of their own
(``flight_config``): the launch angles, the canopies' drag, the drogue's delay, the atmosphere and the
turbulence intensity in their own sections, the vehicle's departures in ``perturbation``, and its
seed the flight's turbulence seed (so its sensor noise is its own too). The config is written beside
the recording, so ``rocket-twin run --config <flight>/config.yaml`` flies the same flight through the
node graph.

Output, ``runs/<name>/``:

- ``flight_NNNN/flight_NNNN.mcap`` (rosbag2 layout, ``metadata.yaml`` beside it): the topics of
  ``TOPIC_KEYS`` (sensors, ground truth, TF, events, /clock), the bytes the graph's nodes publish
  (the same conversion functions) at the log times its recorder gives them;
- ``flight_NNNN/config.yaml``: the flight's mission;
- ``index.csv``: one row per flight: its drawn inputs (``input_*``), its seed, its outcome
  (apogee, maxima, event times, touchdown point, messages written) and its file.

The flights run in parallel on a local Dask cluster of processes (``--workers``; 0: in this process),
one task per flight; each worker writes its own files.
"""
from __future__ import annotations

import os
import time
from dataclasses import dataclass, field
from pathlib import Path

from rocket_core.config import config_from_dict
from rocket_core.config_base import ConfigError
from rocket_core.ros import conversions as cv
from rocket_core.schedule import SENSOR_TOPICS, TOPICS, publish_delays_s

# the topics of a dataset flight: what an estimator reads, its truth, and the clock
TOPIC_KEYS = ("clock", "events") + SENSOR_TOPICS
# variables a dataset flight can fly (each has a place in the mission config)
PERTURBATION = ("drag_factor", "normal_force_factor", "cg_factor", "thrust_factor", "total_impulse_factor",
                "burn_time_factor")
IN_CONFIG = ("elevation_offset_deg", "azimuth_offset_deg", "parachute_cd_factor", "ejection_delay_s", "atmosphere",
             "turbulence_intensity_factor")
ATMOSPHERE_OF_CODE = {0: ("us76", None), 1: ("mil_hdbk_310", None), 2: ("mil_hdbk_310", "high_temperature"),
                      3: ("mil_hdbk_310", "low_temperature")}     # batch.dispersion.ATMOSPHERE_CODES' meaning
OUTCOME = ("apogee_m", "apogee_time_s", "max_speed_mps", "max_mach", "max_dynamic_pressure_pa", "burnout_time_s",
           "rail_exit_time_s", "drogue_deploy_time_s", "main_deploy_time_s", "touchdown_time_s",
           "touchdown_latitude_deg", "touchdown_longitude_deg", "flight_time_s")


@dataclass
class DatasetRun:
    folder: Path
    rows: list = field(default_factory=list)        # one dict per flight (the index's rows)
    wall_s: float = 0.0
    workers: int = 0


def check_dispersion(cfg):
    """Refuse, naming them, the dispersed variables a dataset flight cannot fly yet."""
    from .batch.dispersion import dispersed_names
    bad = [k for k in dispersed_names(cfg.dispersion) if k not in PERTURBATION + IN_CONFIG]
    if bad:
        raise ConfigError(f"dispersion.variables: {', '.join(bad)} cannot be flown by a dataset flight yet (the full "
                          f"models have no place for them in the mission config); accepted: "
                          f"{', '.join(PERTURBATION + IN_CONFIG)}")
    if cfg.mission.real_time_factor is not None:
        raise ConfigError(f"mission.real_time_factor = {cfg.mission.real_time_factor:g}: a dataset is written as "
                          f"fast as possible; accepted: none")


def drawn_inputs(cfg, n_flights: int, flights=None, seed: int | None = None) -> dict:
    """The named draws of the given flights (every dispersed variable, and 'seed': each flight's own)."""
    from .batch import dispersion
    seed = dispersion.run_seed(cfg, seed)
    out = dispersion.draws(cfg.dispersion, seed, n_flights, flights)
    out["seed"] = dispersion.turbulence_seeds(seed, n_flights, flights)
    return out


def flight_config(cfg, inputs: dict, name: str):
    """The mission config of one dataset flight: `inputs` maps each dispersed variable to its drawn value
    (and 'seed' to the flight's seed); validated as any mission file (a draw outside a field's range is
    refused naming the field)."""
    d = cfg.model_dump()
    d["mission"]["name"] = name
    d["mission"]["seed"] = int(inputs["seed"])
    la, rec, env = d["launch"], d["recovery"], d["environment"]
    for k, v in inputs.items():
        v = float(v)
        if k in PERTURBATION:
            d["perturbation"][k] = v
        elif k == "elevation_offset_deg":
            la["elevation_deg"] = cfg.launch.elevation_deg + v
        elif k == "azimuth_offset_deg":
            la["azimuth_deg"] = (cfg.launch.azimuth_deg + v) % 360.0
        elif k == "parachute_cd_factor":
            for c in ("drogue", "main"):
                if rec.get(c):
                    rec[c]["cd0"] = getattr(cfg.recovery, c).cd0 * v
        elif k == "ejection_delay_s" and rec.get("drogue"):
            rec["drogue"]["deploy_delay_s"] = cfg.recovery.drogue.deploy_delay_s + v
        elif k == "atmosphere":
            model, extreme = ATMOSPHERE_OF_CODE[int(v)]
            env["atmosphere"] = model
            if extreme is not None:
                env["mil_hdbk_310"]["extreme"] = extreme
        elif k == "turbulence_intensity_factor":
            env["turbulence"]["intensity_factor"] = cfg.environment.turbulence.intensity_factor * v
    # (its base_dir is the mission's: the file names in it resolve as the mission's do, wherever it is written)
    return config_from_dict(d, source=f"dataset flight {name}", base_dir=cfg.base_dir)


def flight_messages(cfg, models=None):
    """Fly one mission in process and return (FlightResult, [(topic key, log time ns, CDR bytes)]): the
    dataset topics as the graph's nodes publish them and its recorder stamps them."""
    from .inprocess import run_inprocess
    from rocket_virtual_sensor.conversions import step_messages
    delays = {k: round(v * 1e9) for k, v in publish_delays_s(cfg).items()}
    out = []

    def on_step(k, vs, env, aero, rec, sens, events, elastic):
        out.append(("clock", None, cv.clock_to_cdr(vs.t)))
        for e in events:
            out.append(("events", None, cv.event_to_cdr(e)))
        for key, data in step_messages(sens):
            out.append((key, delays.get(key), data))
    res = run_inprocess(cfg, on_step=on_step, models=models)
    return res, out


def write_flight(cfg, folder: Path) -> dict:
    """Fly one dataset flight and write its recording and config into `folder`; returns its index row."""
    import yaml

    from rocket_core.results import summarize
    from rocket_core.ros.qos import offered_qos_yaml

    from .mcap_io import BagWriter, stamp_ns
    folder.mkdir(parents=True, exist_ok=True)
    d = cfg.model_dump(mode="json")
    (folder / "config.yaml").write_text(yaml.safe_dump(d, sort_keys=False))
    t0 = time.perf_counter()
    res, messages = flight_messages(cfg)
    bag = BagWriter(folder, cfg.mission.name, cfg.recorder.chunk_size_bytes)
    bag.custom_data["dataset_flight"] = cfg.mission.name
    for key in TOPIC_KEYS:
        topic = TOPICS[key]
        bag.add_topic(topic.name, topic.type, offered_qos_yaml(topic))
    for key, delay, data in messages:
        topic = TOPICS[key]
        # what a recorder in another process receives over DDS: the serialised payload padded with zeros to a
        # multiple of 4 bytes (a NavSatFix, 133 bytes from the codec and from rclpy, is recorded as 136)
        data += b"\0" * (-len(data) % 4)
        bag.write(topic.name, data, stamp_ns(data, topic.type) + delay if delay else None)
    bag.close()
    s = summarize(res)
    row = {k: getattr(s, k) for k in OUTCOME}
    row.update(outcome=res.outcome, messages=len(messages), wall_s=time.perf_counter() - t0,
               file=str(bag.path.relative_to(folder.parent)))
    return row


def _fly_one(cfg, i: int, inputs: dict, folder: Path) -> dict:
    name = f"{cfg.mission.name}_{i:04d}"
    fc = flight_config(cfg, inputs, name)
    row = {"flight": i, "name": name}
    row.update({f"input_{k}": (int(v) if k == "seed" else float(v)) for k, v in inputs.items()})
    row.update(write_flight(fc, folder / f"flight_{i:04d}"))
    return row


def write_dataset(cfg, flights: int, folder: Path, workers: int | None = None, seed: int | None = None,
                  first: int = 0, progress: bool = True) -> DatasetRun:
    """Write flights first .. first + flights - 1 of the dataset of `cfg` into `folder` (see the module)."""
    check_dispersion(cfg)
    if flights < 1:
        raise ConfigError(f"--flights {flights}: accepted an integer >= 1")
    n_total = first + flights
    idx = list(range(first, n_total))
    named = drawn_inputs(cfg, n_total, idx, seed)
    inputs = [{k: v[j] for k, v in named.items()} for j in range(len(idx))]
    for i, inp in zip(idx, inputs):        # every flight's config is valid before any flies
        flight_config(cfg, inp, f"{cfg.mission.name}_{i:04d}")
    folder.mkdir(parents=True, exist_ok=True)
    run = DatasetRun(folder)
    t0 = time.perf_counter()
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=flights, unit="flight", desc="dataset")
    workers = (os.cpu_count() or 1) if workers is None else workers
    if workers == 0:
        for i, inp in zip(idx, inputs):
            run.rows.append(_fly_one(cfg, i, inp, folder))
            if bar is not None:
                bar.update(1)
    else:
        from .batch.engine import dask_client
        from dask.distributed import as_completed
        with dask_client(workers, None, True) as (client, n):
            run.workers = n
            futures = [client.submit(_fly_one, cfg, i, inp, folder, pure=False) for i, inp in zip(idx, inputs)]
            for f in as_completed(futures):
                run.rows.append(f.result())
                if bar is not None:
                    bar.update(1)
    if bar is not None:
        bar.close()
    run.rows.sort(key=lambda r: r["flight"])
    run.wall_s = time.perf_counter() - t0
    write_index(run.rows, folder / "index.csv")
    return run


def write_index(rows: list, path: Path):
    import pyarrow as pa
    import pyarrow.csv as pacsv
    cols = list(rows[0])
    pacsv.write_csv(pa.table({c: [r.get(c) for r in rows] for c in cols}), path)


def read_flight(mcap_path: Path) -> dict:
    """topic name -> sorted [(log time ns, bytes)] of a recording (for comparing flights)."""
    from mcap.reader import make_reader
    out = {}
    with open(mcap_path, "rb") as f:
        for _, ch, m in make_reader(f).iter_messages():
            out.setdefault(ch.topic, []).append((m.log_time, bytes(m.data)))
    return {k: sorted(v) for k, v in out.items()}
