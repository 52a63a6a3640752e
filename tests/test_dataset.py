"""Sensor datasets over dispersed flights (issue 12, point 6): a dataset flight is its drawn inputs flown by the
full models; it flies what the Monte Carlo's flight i flies, it is what the node graph records for the same
inputs, and it depends on its index only."""
import math

import pytest

from rocket_bringup import dataset
from rocket_bringup.batch import dispersion
from rocket_bringup.batch.flight import NO_TOUCHDOWN
from rocket_bringup.batch.params import BatchModel, results_table
from rocket_bringup.inprocess import run_inprocess
from rocket_core.config_tools import with_sections
from rocket_core.config_base import ConfigError
from rocket_core.config_dispersion import VariableCfg
from rocket_core.results import summarize
from rocket_core.schedule import TOPICS
from rocket_dynamics.motor import load_motor



def test_a_dispersed_motor_scales_or_keeps_its_total_impulse(default_cfg):
    m = default_cfg.vehicle.motor
    curve = load_motor(default_cfg.resolve(m.eng_file), default_cfg.resolve(m.rse_file))
    i0, tb = curve.total_impulse(), curve.burn_time_s
    assert curve.perturbed() is curve
    hot = curve.perturbed(thrust_factor=1.02, total_impulse_factor=1.05)
    assert hot.total_impulse() == pytest.approx(i0 * 1.02 * 1.05, rel=1e-12) and hot.burn_time_s == tb
    slow = curve.perturbed(burn_time_factor=1.25)     # stretched: the same impulse over 1.25 times the time
    assert slow.total_impulse() == pytest.approx(i0, rel=1e-12) and slow.burn_time_s == pytest.approx(1.25 * tb)
    assert slow.thrust(1.25 * 1.0) == pytest.approx(curve.thrust(1.0) / 1.25, rel=1e-12)
    assert slow.propellant(1.25 * 2.0) == pytest.approx(curve.propellant(2.0), rel=1e-12)


def test_a_dispersed_vehicle_moves_its_moments_to_the_moved_cg(default_cfg):
    """Table 3 of the paper: C_A x f_cd; C_N, C_m x f_cn; about a CG moved by dx aft, C_m' = C_m + C_N dx / d
    (positive nose up, x from the nose)."""
    from rocket_aero.model import AeroModel
    from rocket_dynamics.mass import MassModel
    f_cd, f_cn, f_cg = 1.1, 0.9, 1.02
    disp = with_sections(default_cfg, perturbation={"drag_factor": f_cd, "normal_force_factor": f_cn,
                                                    "cg_factor": f_cg})
    mass = MassModel.from_config(default_cfg)
    nominal = AeroModel.from_config(default_cfg, mass)
    moved = AeroModel(disp.aero, disp.vehicle.length_m, nominal.db, disp.perturbation)
    mp = mass.at(1.0)
    args = (1.5, math.radians(3.0), math.radians(1.0), mp.mass, True)
    c0, c = nominal.coefficients(*args), moved.coefficients(*args, x_cg=mp.x_cg)
    dx_d = mp.x_cg * (f_cg - 1.0) / nominal.db.d_ref
    assert c.ca == pytest.approx(f_cd * c0.ca, rel=1e-14)
    assert c.cn == pytest.approx(f_cn * c0.cn, rel=1e-14) and c.cy == pytest.approx(f_cn * c0.cy, rel=1e-14)
    assert c.cm == pytest.approx(f_cn * c0.cm + f_cn * c0.cn * dx_d, rel=1e-12)
    # the CG moved aft by 2 % of its 1.9 m: the static margin shrinks by dx / d (the centre of pressure is kept)
    assert -c.cm / c.cn == pytest.approx(-c0.cm / c0.cn - dx_d, rel=1e-12)
    with pytest.raises(ValueError, match="x_cg is needed"):
        moved.coefficients(*args)
    # the navigation filter's model stays the nominal vehicle's; the batch path refuses a perturbation by name
    from rocket_bringup.batch.params import BatchUnsupported
    with pytest.raises(BatchUnsupported, match="perturbation"):
        BatchModel(disp)


ALL_VARIABLES = {   # every variable a dataset flight can fly, wide enough to move every part of the flight
    "drag_factor": VariableCfg(distribution="normal", mean=1.0, sigma=0.05),
    "normal_force_factor": VariableCfg(distribution="normal", mean=1.0, sigma=0.05),
    "cg_factor": VariableCfg(distribution="normal", mean=1.0, sigma=0.01),
    "parachute_cd_factor": VariableCfg(distribution="normal", mean=1.0, sigma=0.1),
    "thrust_factor": VariableCfg(distribution="normal", mean=1.0, sigma=0.02),
    "total_impulse_factor": VariableCfg(distribution="uniform", low=0.97, high=1.03),
    "burn_time_factor": VariableCfg(distribution="uniform", low=0.9, high=1.1),
    "elevation_offset_deg": VariableCfg(distribution="normal", mean=0.0, sigma=1.0),
    "azimuth_offset_deg": VariableCfg(distribution="normal", mean=0.0, sigma=5.0),
    "ejection_delay_s": VariableCfg(distribution="uniform", low=-0.5, high=1.0),
    "atmosphere": VariableCfg(distribution="choice", values=["us76", "mil_hdbk_310", "hot_day", "cold_day"]),
    "turbulence_intensity_factor": VariableCfg(distribution="uniform", low=0.5, high=2.0),
}


def test_a_dataset_flight_flies_what_the_monte_carlo_flies(default_cfg):
    """Two implementations of the dispersion: the batch kernel applies the draws to its own tables, a dataset
    flight writes them into a mission config that the full models read. Without the aeroelastic increments
    (which the batch path leaves out) the two flights agree to round-off, for every variable at once."""
    cfg = with_sections(default_cfg, mission={"max_time_s": 48.0}, structure={"coupling": "none"},
                environment={"turbulence": {"enabled": True}, "gust": {"enabled": True}},
                dispersion={"variables": ALL_VARIABLES})
    seed, n = 7, 4
    named = dispersion.draws(cfg.dispersion, seed, n)
    named["turbulence_seed"] = dispersion.turbulence_seeds(seed, n)
    batch = results_table(BatchModel(cfg).run(named, turbulence_seeds=named["turbulence_seed"]))
    inputs = dataset.drawn_inputs(cfg, n, seed=seed)
    assert list(inputs["seed"]) == list(named["turbulence_seed"])
    for i in (0,):          # (its atmosphere is a hot day: the choice maps to the MIL-HDBK-310 profile it names)
        row = {k: v[i] for k, v in inputs.items()}
        fc = dataset.flight_config(cfg, row, f"f{i}")
        assert row["atmosphere"] == 2.0 and fc.environment.atmosphere == "mil_hdbk_310" \
            and fc.environment.mil_hdbk_310.extreme == "high_temperature"
        s = summarize(run_inprocess(fc, sensors=False))
        assert batch["status"][i] == NO_TOUCHDOWN         # (cut at 48 s, under the drogue)
        for key in ("apogee_m", "apogee_time_s", "max_speed_mps", "max_mach", "max_dynamic_pressure_pa",
                    "rail_exit_time_s", "rail_exit_speed_mps", "burnout_time_s", "drogue_deploy_time_s"):
            assert float(batch[key][i]) == pytest.approx(float(getattr(s, key)), rel=1e-9), (i, key)


def test_a_variable_a_dataset_cannot_fly_is_refused_by_name(default_cfg, tmp_path):
    cfg = with_sections(default_cfg, dispersion={"variables": {"dry_mass_factor": VariableCfg(distribution="normal",
                                                                                      mean=1.0, sigma=0.01)}})
    with pytest.raises(ConfigError, match="dry_mass_factor cannot be flown by a dataset flight yet.*accepted: "
                                          "drag_factor"):
        dataset.write_dataset(cfg, 2, tmp_path / "ds", workers=0, progress=False)
    assert not (tmp_path / "ds").exists()
    far = with_sections(default_cfg, dispersion={"variables": {"ejection_delay_s": VariableCfg(
        distribution="uniform", low=-5.0, high=-4.0)}})
    with pytest.raises(ConfigError, match="recovery.drogue.deploy_delay_s"):     # a draw outside the field's range
        dataset.write_dataset(far, 2, tmp_path / "ds", workers=0, progress=False)


def test_flight_i_depends_on_its_index_only_and_the_index_lists_it(short_dataset):
    import pyarrow.csv as pacsv
    cfg, run, tmp = short_dataset
    assert run.workers == 2
    alone = dataset.write_dataset(cfg, 1, tmp / "alone", workers=0, first=1, progress=False)
    a = dataset.read_flight(run.folder / "flight_0001" / "det_0001.mcap")
    b = dataset.read_flight(alone.folder / "flight_0001" / "det_0001.mcap")
    assert a == b and {TOPICS[k].name for k in dataset.TOPIC_KEYS} == set(a)
    assert a != dataset.read_flight(run.folder / "flight_0000" / "det_0000.mcap")
    index = pacsv.read_csv(run.folder / "index.csv").to_pydict()
    assert index["flight"] == [0, 1] and index["name"] == ["det_0000", "det_0001"]
    drawn = dataset.drawn_inputs(cfg, 2)
    for k in drawn:
        assert index[f"input_{k}"] == list(drawn[k]), k
    assert index["messages"][1] == sum(len(v) for v in a.values())
    assert len(a["/imu/data"]) == 1 + 4 * 900 and len(a["/clock"]) == 901
