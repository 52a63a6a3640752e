"""The batch runner and the Monte Carlo engine (issue 10): one physics, flight i independent of batch and
worker, statistics against first- and second-order estimates, outputs read back by other readers."""
import json
import math
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from rocket_bringup.batch import dispersion, engine
from rocket_bringup.batch.flight import OK, RESULTS
from rocket_bringup.batch.params import BatchModel, results_table
from rocket_core.config import config_from_dict
from rocket_core.config_base import ConfigError
from rocket_core.config_dispersion import DispersionCfg, VariableCfg
from rocket_core.config_tools import with_fields, with_sections
from rocket_core.results import summarize

N_FLIGHTS = 32                   # flights of the shared run (odd batches of 7 leave a short last one)


@pytest.fixture(scope="module")
def rigid_cfg(default_cfg):
    """The default mission without the aeroelastic increments (the batch path does not fly them)."""
    return with_fields(default_cfg, "structure", coupling="none")


@pytest.fixture(scope="module")
def apogee_cfg(default_cfg):
    """Flights cut 3 s after the nominal apogee (39.1 s): enough for apogee statistics, 7 x cheaper."""
    return with_sections(default_cfg, mission={"max_time_s": 42.0})


def _apogees(cfg, variables, n, sampler="mc", seed=1):
    c = with_sections(cfg, dispersion={"variables": variables, "sampler": sampler})
    run = engine.run_monte_carlo(c, flights=n, workers=2, seed=seed, progress=False)   # 2 threads
    return run.results["apogee_m"]


def _nominal_apogee(cfg, **draws):
    m = BatchModel(cfg)
    d = m.nominal_draws(1)
    for k, v in draws.items():
        d[k] = np.array([v])
    return float(m.run(d)[0, RESULTS.index("apogee_m")])


# ---------------------------------------------------------------------------------------- one physics
def test_nominal_batch_flight_equals_the_in_process_runner(rigid_cfg, nominal_inprocess):
    from rocket_bringup.inprocess import run_inprocess
    ref = run_inprocess(rigid_cfg, sensors=False)
    s = summarize(ref)
    m = BatchModel(rigid_cfg)
    out = m.run(m.nominal_draws(1))
    got = results_table(out)
    assert got["status"][0] == OK
    print(f"\nbatch: apogee {float(got['apogee_m'][0])!r} m, touchdown {float(got['touchdown_time_s'][0])!r} s; "
          f"in process: apogee {s.apogee_m!r} m, touchdown {s.touchdown_time_s!r} s")
    for key in ("apogee_m", "apogee_time_s", "max_speed_mps", "max_mach", "max_dynamic_pressure_pa",
                "max_alpha_ascent_deg", "rail_exit_time_s", "rail_exit_speed_mps", "burnout_time_s",
                "drogue_deploy_time_s", "main_deploy_time_s", "touchdown_time_s", "touchdown_latitude_deg",
                "touchdown_longitude_deg", "steps"):
        assert float(got[key][0]) == pytest.approx(float(getattr(s, key)), rel=1e-9), key
    y_ref = np.array(ref.final_state, float)
    y = out[0, -13:]
    for sl in (slice(0, 3), slice(3, 6), slice(6, 10), slice(10, 13)):     # each block to 1e-9 of its size
        assert np.max(np.abs(y[sl] - y_ref[sl])) <= 1e-9 * max(np.max(np.abs(y_ref[sl])), 1e-9)
    # against today's default mission (one-way aeroelastic increments on): the difference is their effect
    d = summarize(nominal_inprocess)
    assert got["apogee_m"][0] == pytest.approx(d.apogee_m, abs=0.05)
    assert got["touchdown_time_s"][0] == pytest.approx(d.touchdown_time_s, abs=0.02)


@pytest.fixture(scope="module")
def run_ref(rigid_cfg):
    return engine.run_monte_carlo(rigid_cfg, flights=N_FLIGHTS, workers=0, batch_size=N_FLIGHTS, progress=False)


def test_flight_i_is_the_same_alone_in_any_batch_and_on_any_number_of_workers(rigid_cfg, run_ref):
    ref = run_ref
    runs = {"batches of 7": engine.run_monte_carlo(rigid_cfg, flights=N_FLIGHTS, workers=0, batch_size=7, progress=False),
            "batches of 1, 2 threads": engine.run_monte_carlo(rigid_cfg, flights=N_FLIGHTS, workers=2, batch_size=1,
                                                              progress=False),
            "1 Dask worker process": engine.run_monte_carlo(rigid_cfg, flights=N_FLIGHTS, workers=1, batch_size=7,
                                                            processes=True, progress=False)}
    for name, run in runs.items():
        assert run.n == N_FLIGHTS, name
        for k, v in ref.inputs.items():
            assert np.array_equal(run.inputs[k], v), (name, k)
        for k in RESULTS:
            np.testing.assert_allclose(run.results[k], ref.results[k], rtol=1e-9, atol=0, err_msg=f"{name}: {k}")
    m = BatchModel(rigid_cfg)
    disp = rigid_cfg.dispersion
    for i in (0, 13, 31):                                         # alone: a batch of one
        named = dispersion.draws(disp, ref.seed, N_FLIGHTS, flights=[i])
        for k, v in named.items():
            assert v[0] == ref.inputs[k][i], k
        out = results_table(m.run(named))
        for k in RESULTS:
            assert out[k][0] == pytest.approx(ref.results[k][i], rel=1e-9, nan_ok=True), (i, k)
    assert np.all(ref.results["status"] == OK)
    assert len(set(ref.results["apogee_m"])) == N_FLIGHTS               # the flights do differ


def test_lhs_and_sobol_rows_do_not_depend_on_the_batch(rigid_cfg):
    for sampler in ("lhs", "sobol"):
        disp = rigid_cfg.dispersion.model_copy(update={"sampler": sampler})
        whole = dispersion.uniforms(disp, 7, 32)
        assert np.array_equal(dispersion.uniforms(disp, 7, 32, flights=[5, 30]), whole[[5, 30]])
        # a Latin hypercube puts exactly one point in each of the 32 strata of every variable
        if sampler == "lhs":
            for c in range(whole.shape[1]):
                assert sorted(np.floor(whole[:, c] * 32).astype(int)) == list(range(32))


# ---------------------------------------------------------------------------------------- statistics
def test_drag_only_apogee_spread_matches_the_first_order_estimate(apogee_cfg):
    h = 0.01
    slope = (_nominal_apogee(apogee_cfg, drag_factor=1 + h) - _nominal_apogee(apogee_cfg, drag_factor=1 - h)) / (2 * h)
    sigma_est = abs(slope) * 0.004
    a = _apogees(apogee_cfg, {"drag_factor": {"distribution": "normal", "mean": 1.0, "sigma": 0.004}}, 300)
    print(f"\nd apogee / d drag factor = {slope:.1f} m; first-order sigma {sigma_est:.2f} m, Monte Carlo "
          f"{np.std(a, ddof=1):.2f} m (300 flights)")
    assert slope < 0                                               # more drag, lower apogee
    assert np.std(a, ddof=1) == pytest.approx(sigma_est, rel=0.10)


def test_table6_mean_apogee_is_nominal_plus_its_second_order_shift(apogee_cfg):
    disp = DispersionCfg()                                         # Table 6
    a0 = _nominal_apogee(apogee_cfg)
    shift = 0.0
    for name, var in disp.variables.items():
        h = 2.0 * var.sigma
        ap = _nominal_apogee(apogee_cfg, **{name: var.mean + h})
        am = _nominal_apogee(apogee_cfg, **{name: var.mean - h})
        shift += 0.5 * (ap - 2.0 * a0 + am) / (h * h) * var.sigma ** 2
    a = _apogees(apogee_cfg, {k: v.model_dump(exclude_none=True) for k, v in disp.variables.items()}, 300)
    se = np.std(a, ddof=1) / math.sqrt(len(a))
    print(f"\nnominal {a0:.2f} m, second-order shift {shift:.2f} m, Monte Carlo mean {np.mean(a):.2f} m "
          f"+- {se:.2f} (1 SE, 300 flights)")
    assert abs(np.mean(a) - (a0 + shift)) < 3.0 * se


def test_latin_hypercube_beats_plain_monte_carlo_on_the_mean_apogee(apogee_cfg):
    variables = {k: v.model_dump(exclude_none=True) for k, v in DispersionCfg().variables.items()}
    means = {s: [np.mean(_apogees(apogee_cfg, variables, 24, sampler=s, seed=seed)) for seed in range(8)]
             for s in ("mc", "lhs")}
    spread = {s: np.std(v, ddof=1) for s, v in means.items()}
    print(f"\nstandard deviation of the 24-flight mean apogee over 8 seeds: {spread}")
    # the same standard error with fewer flights: var(mean) ~ sigma^2 / n, so n_lhs / n_mc = (spread ratio)^2
    assert spread["lhs"] < 0.7 * spread["mc"]


# ---------------------------------------------------------------------------------------- outputs
def test_outputs_are_written_and_read_back_by_other_readers(run_ref, rigid_cfg, tmp_path):
    import matplotlib.image as mpimg
    import pyarrow.csv as pacsv
    import pyarrow.parquet as pq
    from rocket_bringup.batch.report import write_outputs
    stats = write_outputs(run_ref, rigid_cfg, tmp_path)
    t = pq.read_table(tmp_path / "flights.parquet")
    assert t.num_rows == N_FLIGHTS
    for col in ("input_drag_factor", "input_elevation_offset_deg", "apogee_m", "max_speed_mps", "max_mach",
                "max_dynamic_pressure_pa", "max_alpha_ascent_deg", "rail_exit_time_s", "drogue_deploy_time_s",
                "touchdown_latitude_deg", "touchdown_longitude_deg", "touchdown_east_m", "touchdown_north_m",
                "status", "status_reason"):
        assert col in t.column_names, col
    np.testing.assert_array_equal(t.column("apogee_m").to_numpy(), run_ref.results["apogee_m"])
    c = pacsv.read_csv(tmp_path / "flights.csv")
    np.testing.assert_allclose(c.column("touchdown_range_m").to_numpy(), t.column("touchdown_range_m").to_numpy())
    gj = json.loads((tmp_path / "touchdown.geojson").read_text())
    assert gj["type"] == "FeatureCollection"
    points = [f for f in gj["features"] if f["geometry"]["type"] == "Point"]
    rings = [f for f in gj["features"] if f["geometry"]["type"] == "Polygon"]
    assert len(points) == N_FLIGHTS and [f["properties"]["sigma"] for f in rings] == [1, 2, 3]
    for f in rings:                                     # RFC 7946: closed linear rings of [lon, lat]
        ring = f["geometry"]["coordinates"][0]
        assert ring[0] == pytest.approx(ring[-1]) and len(ring) >= 4
        assert all(-180 <= lon <= 180 and -90 <= lat <= 90 for lon, lat in ring)
    kml = ET.parse(tmp_path / "touchdown.kml").getroot()
    ns = {"k": "http://www.opengis.net/kml/2.2"}
    assert len(kml.findall(".//k:Point", ns)) == N_FLIGHTS and len(kml.findall(".//k:Polygon", ns)) == 3
    for name in ("touchdown.png", "apogee_range_histograms.png", "convergence.png"):
        img = mpimg.imread(tmp_path / name)
        assert img.ndim == 3 and img.shape[0] > 200 and img.std() > 0.01, name
    assert stats["flights_ok"] == N_FLIGHTS
    s = (tmp_path / "summary.txt").read_text()
    assert "Apogee above site" in s and "Touchdown 1-sigma ellipse" in s


def test_one_sigma_ellipse_holds_39_percent_of_gaussian_points():
    from rocket_bringup.batch.report import ellipse, inside
    rng = np.random.default_rng(3)
    cov = np.array([[900.0, 250.0], [250.0, 100.0]])
    pts = rng.multivariate_normal([40.0, -10.0], cov, size=20000)
    mu, c = pts.mean(axis=0), np.cov(pts.T)
    for k, expected in ((1, 1 - math.exp(-0.5)), (2, 1 - math.exp(-2.0)), (3, 1 - math.exp(-4.5))):
        assert inside(pts, mu, c, k).mean() == pytest.approx(expected, abs=0.01)
    # the drawn ellipse is the Mahalanobis contour
    ring = ellipse(mu, c, 1.0)
    d = ring - mu
    m2 = np.einsum("ij,jk,ik->i", d, np.linalg.inv(c), d)
    np.testing.assert_allclose(m2, 1.0, rtol=1e-9)


# ---------------------------------------------------------------------------------------- bad input
@pytest.mark.parametrize("variables, says", [
    ({"drag_factor": {"distribution": "normal", "mean": 1.0, "sigma": -0.1}}, ["sigma", "-0.1", "greater than"]),
    ({"drag_coefficient": {"distribution": "normal", "mean": 1.0, "sigma": 0.1}},
     ["drag_coefficient", "unknown variable", "drag_factor"]),
    ({"drag_factor": {"distribution": "gaussian", "mean": 1.0, "sigma": 0.1}}, ["distribution", "gaussian", "normal"]),
    ({"atmosphere": {"distribution": "choice", "values": ["tropical"]}}, ["tropical", "hot_day"]),
    ({"turbulence_seed": {"distribution": "uniform", "low": 0, "high": 9}},
     ["turbulence_seed", "its own turbulence seed"]),
])
def test_bad_dispersion_is_refused_naming_field_value_and_accepted(default_cfg, variables, says):
    data = default_cfg.model_dump()
    data["dispersion"] = {"variables": variables}
    with pytest.raises(ConfigError) as exc:
        config_from_dict(data, base_dir=default_cfg.base_dir)
    for word in says:
        assert word in str(exc.value), (word, str(exc.value))


def test_bad_sampler_and_zero_flights_are_refused_before_any_flight(default_cfg, tmp_path):
    data = default_cfg.model_dump()
    data["dispersion"] = {"sampler": "halton"}
    with pytest.raises(ConfigError) as exc:
        config_from_dict(data, base_dir=default_cfg.base_dir)
    assert "dispersion.sampler" in str(exc.value) and "halton" in str(exc.value) and "'lhs'" in str(exc.value)
    for args, says in ((["--flights", "0"], "--flights: 0: accepted an integer >= 1"),
                       (["--sampler", "halton"], "invalid choice: 'halton'")):
        p = subprocess.run([sys.executable, "-m", "rocket_bringup.cli", "mc", "--runs-dir", str(tmp_path)] + args,
                           capture_output=True, text=True, timeout=120)
        assert p.returncode == 2 and says in p.stderr, p.stderr
        assert "Traceback" not in p.stderr
    assert not any(tmp_path.iterdir())                           # nothing flown, nothing written


def test_a_mission_the_batch_path_cannot_fly_is_refused_by_name(default_cfg):
    from rocket_bringup.batch.params import BatchUnsupported
    cfg = with_sections(default_cfg, mission={"co_simulation": "load_hold"})
    with pytest.raises(BatchUnsupported, match="mission.co_simulation = 'load_hold'"):
        BatchModel(cfg)
    with pytest.raises(BatchUnsupported, match="mission.pad_hold_s = 10: a pad hold is for the sensor feed"):
        BatchModel(with_sections(default_cfg, mission={"pad_hold_s": 10.0}))


def test_turbulence_gust_and_wind_fly_the_same_through_the_batch_path(rigid_cfg):
    """Moderate turbulence, the 1-cosine gust and a power-law wind over the ascent: the batch kernel draws
    the same turbulence stream (numba's Generator reproduces numpy's) and agrees with the in-process runner;
    a turbulent flight amplifies the last-bit differences of the compiled maths (measured 1.8e-10, 2026-12-18)."""
    from rocket_bringup.inprocess import run_inprocess
    cfg = with_sections(rigid_cfg, mission={"max_time_s": 45.0},
                environment={"turbulence": {"enabled": True}, "gust": {"enabled": True},
                             "wind": {"model": "power_law", "speed_mps": 6.0, "from_direction_deg": 250.0}})
    s = summarize(run_inprocess(cfg, sensors=False))
    m = BatchModel(cfg)
    got = results_table(m.run(m.nominal_draws(1)))
    for key in ("apogee_m", "max_speed_mps", "max_mach", "max_alpha_ascent_deg", "max_beta_ascent_deg",
                "rail_exit_time_s", "drogue_deploy_time_s"):
        assert float(got[key][0]) == pytest.approx(float(getattr(s, key)), rel=1e-8), key
    assert s.max_beta_ascent_deg > 1.0                            # the turbulence and the wind did act
    run = engine.run_monte_carlo(cfg, flights=6, workers=0, batch_size=4, progress=False)
    seeds = run.inputs["turbulence_seed"]
    assert len(set(seeds)) == 6 and len(set(run.results["max_beta_ascent_deg"])) == 6
    alone = m.run(dispersion.draws(cfg.dispersion, run.seed, 6, flights=[4]), turbulence_seeds=seeds[4:5])
    assert results_table(alone)["apogee_m"][0] == run.results["apogee_m"][4]


def test_variable_defaults_are_table_6():
    v = DispersionCfg().variables
    assert {k: (x.mean, x.sigma) for k, x in v.items()} == {
        "drag_factor": (1.0, 0.004), "normal_force_factor": (1.0, 0.0315), "cg_factor": (1.0, 0.00612),
        "parachute_cd_factor": (1.0, 0.1), "thrust_factor": (1.0, 0.0011), "elevation_offset_deg": (0.0, 1.0),
        "azimuth_offset_deg": (0.0, 1.0)}
    assert all(isinstance(x, VariableCfg) and x.distribution == "normal" for x in v.values())


def test_kept_traces_are_the_flights_own_history(apogee_cfg, tmp_path):
    import matplotlib.image as mpimg
    import pyarrow.parquet as pq
    from rocket_bringup.batch.report import write_outputs
    run = engine.run_monte_carlo(apogee_cfg, flights=10, workers=0, batch_size=2, keep_traces=3, progress=False)
    assert sorted(run.traces) == [0, 1, 2]
    write_outputs(run, apogee_cfg, tmp_path)
    t = pq.read_table(tmp_path / "traces.parquet").to_pydict()
    for i in range(3):
        rows = [j for j, f in enumerate(t["flight"]) if f == i]
        assert len(rows) == run.results["steps"][i]                     # one row per exchange step
        assert max(t["height_agl_m"][j] for j in rows) == run.results["apogee_m"][i]
        assert max(t["speed_mps"][j] for j in rows) == run.results["max_speed_mps"][i]
    assert mpimg.imread(tmp_path / "trajectories.png").ndim == 3


def test_until_stops_at_the_first_batch_where_the_confidence_half_widths_are_met(rigid_cfg):
    run = engine.run_monte_carlo(rigid_cfg, flights=400, workers=0, batch_size=16, until=0.05, progress=False)
    assert run.stopped_by_rule and run.n % 16 == 0 and engine.MIN_FLIGHTS_FOR_RULE <= run.n < 400
    ok = run.results["status"] == OK
    rng = engine.touchdown_range(run.results, rigid_cfg)
    assert max(engine.half_widths(run.results["apogee_m"][ok], rng[ok])) <= 0.05
    prev = slice(0, run.n - 16)                                   # one batch fewer did not meet it
    if run.n - 16 >= engine.MIN_FLIGHTS_FOR_RULE:
        assert max(engine.half_widths(run.results["apogee_m"][prev], rng[prev])) > 0.05


def test_an_existing_dask_cluster_flies_the_same_flights(rigid_cfg, run_ref):
    """--scheduler: a scheduler and two single-threaded worker processes started as a user would."""
    import socket
    import time
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    addr = f"tcp://127.0.0.1:{port}"
    dask = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
    sched = subprocess.Popen(dask + ["--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    work = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", addr, "--nthreads", "1",
                             "--nworkers", "2", "--no-dashboard"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        from dask.distributed import Client
        with Client(addr, timeout=60) as c:
            c.wait_for_workers(2, timeout=60)
        run = engine.run_monte_carlo(rigid_cfg, flights=N_FLIGHTS, scheduler=addr, batch_size=16, progress=False)
        assert run.workers == 2
        for k in RESULTS:
            np.testing.assert_allclose(run.results[k], run_ref.results[k], rtol=1e-9, atol=0, err_msg=k)
    finally:
        for p in (work, sched):
            p.terminate()
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
        time.sleep(0.5)


def test_failed_flights_are_kept_with_their_reason(rigid_cfg):
    from rocket_bringup.batch.flight import MACH_CLAMPED, NO_RAIL_EXIT, NON_FINITE, STATUS
    m = BatchModel(rigid_cfg)
    d = m.nominal_draws(4)
    d["thrust_factor"] = np.array([1.0, 0.01, 2.0, 1.0])        # nominal; below weight; past Mach 2.6
    d["drag_factor"] = np.array([1.0, 1.0, 1.0, np.nan])        # a non-finite coefficient
    res = results_table(m.run(d))
    assert list(res["status"]) == [OK, NO_RAIL_EXIT, MACH_CLAMPED, NON_FINITE], [STATUS[s] for s in res["status"]]
    assert res["max_mach"][2] > 2.6 and res["mach_clamped_steps"][2] > 0     # the tables end at Mach 2.6
    assert math.isnan(res["rail_exit_time_s"][1]) and res["apogee_m"][1] < 1.0
    assert res["apogee_m"][0] == pytest.approx(_nominal_apogee(rigid_cfg), abs=1e-6)   # its neighbours did not matter
