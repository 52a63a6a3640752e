"""The documented database file: round trip, coefficient-by-coefficient overrides, refusals."""
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from rocket_aero.database import AeroDatabaseError, CoefficientLookup
from rocket_aero.dbfile import FORMAT, apply_overrides, load_database, load_tables, save_database
from rocket_aero.generator import Generator
from rocket_aero.model import AeroModel
from rocket_core.config import load_config

CONFIG = Path(__file__).resolve().parents[2] / "rocket_bringup" / "config" / "ad_astra_ii.yaml"


@pytest.fixture(scope="module")
def generated(mission):
    cfg, mm = mission
    return cfg, mm, Generator.from_config(cfg, mm).build()


def override_file(tmp_path, name, value, mach=(0.0, 1.0, 3.0), masses=(20.0, 40.0)):
    axes = {"mass_kg": list(masses), "mach": list(mach)}
    data = [[value] * len(mach) for _ in masses]
    doc = {"format": FORMAT, "reference": {"area_m2": math.pi * 0.131 ** 2 / 4, "length_m": 0.131},
           "coefficients": {name: {"axes": axes, "data": data}}}
    p = tmp_path / f"{name}.yaml"
    p.write_text(yaml.safe_dump(doc, sort_keys=False))
    return p


def test_saved_file_loads_back_to_the_same_lookups(tmp_path, generated):
    _, _, db = generated
    p = save_database(db, tmp_path / "db.yaml", "Ad Astra II")
    back = load_database(p)
    a, b = CoefficientLookup(db), CoefficientLookup(back)
    rng = np.random.default_rng(4)
    for _ in range(100):
        m, inc, w = rng.uniform(0, 2.6), rng.uniform(-0.1, 0.1), rng.uniform(22, 33.5)
        for name in ("cn", "cy", "ca_off", "ca_on"):
            assert b.incidence_coefficient(name, m, inc).value == pytest.approx(a.incidence_coefficient(name, m, inc).value,
                                                                              rel=1e-10, abs=1e-12)
        assert b.incidence_coefficient("cm", m, inc, w).value == pytest.approx(
            a.incidence_coefficient("cm", m, inc, w).value, rel=1e-10, abs=1e-12)


def test_override_changes_exactly_that_coefficient(tmp_path, generated):
    cfg, mm, db = generated
    base = AeroModel.from_config(cfg, mm, db)
    over = AeroModel.from_config(cfg, mm, apply_overrides(db, [override_file(tmp_path, "cmq", -500.0)]))
    rng = np.random.default_rng(5)
    fields = [f for f in base.coefficients(1.0, 0.01, 0.0, 30.0, True)._fields]
    for _ in range(200):
        args = (rng.uniform(0, 2.6), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(22, 33.5),
                bool(rng.integers(2)))
        c0, c1 = base.coefficients(*args), over.coefficients(*args)
        for f in fields:
            if f == "cmq":
                assert getattr(c1, f) == -500.0
            else:
                assert getattr(c1, f) == getattr(c0, f), f


def test_override_file_is_used_in_flight(tmp_path, default_cfg_overridden=None):
    from rocket_bringup.inprocess import run_inprocess
    from rocket_core.config_tools import derived_config
    p = override_file(tmp_path, "cmq", -500.0)
    cfg = load_config(derived_config(CONFIG, tmp_path / "c.yaml", {"aero.override_files": [str(p)],
                                                                   "mission.max_time_s": 3.0}))
    seen = []
    run_inprocess(cfg, on_step=lambda k, vs, env, aero, *r: seen.append(aero.coefficients.cmq))
    assert len(seen) == 301 and set(seen) == {-500.0}


@pytest.mark.parametrize("mutate,expect", [
    (lambda d: d["coefficients"]["cmq"]["axes"].__setitem__("mach", [0.0, 3.0, 1.0]),
     "coefficient 'cmq': axis 'mach' must increase strictly"),
    (lambda d: d["coefficients"]["cmq"]["data"][0].__setitem__(1, float("nan")),
     "coefficient 'cmq': data holds a non-finite value"),
    (lambda d: d["coefficients"]["cmq"]["data"].pop(),
     "coefficient 'cmq': data has shape"),
    (lambda d: d["coefficients"]["cmq"]["axes"].__setitem__("altitude_m", [0, 1]),
     "coefficient 'cmq': unknown axis 'altitude_m'"),
    (lambda d: d["coefficients"].__setitem__("cq", {}), "unknown coefficient 'cq'"),
])
def test_malformed_file_is_refused_naming_file_coefficient_and_axis(tmp_path, mutate, expect):
    p = override_file(tmp_path, "cmq", -500.0)
    d = yaml.safe_load(p.read_text())
    mutate(d)
    p.write_text(yaml.safe_dump(d, sort_keys=False))
    with pytest.raises(AeroDatabaseError, match=str(p).replace(".", r"\.") + ": " + expect.replace("(", r"\(")):
        load_tables(p)


def test_axis_order_in_the_file_is_honoured(tmp_path):
    doc = {"format": FORMAT, "reference": {"area_m2": 0.0135, "length_m": 0.131},
           "coefficients": {"cmq": {"axes": {"mach": [0.0, 1.0, 2.0], "mass_kg": [20.0, 30.0]},
                                    "data": [[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]]}}}
    p = tmp_path / "o.yaml"
    p.write_text(yaml.safe_dump(doc, sort_keys=False))
    _, _, tables, _ = load_tables(p)
    t = tables["cmq"]
    assert tuple(t.axes) == ("mass", "mach")
    assert t.data.tolist() == [[1.0, 3.0, 5.0], [2.0, 4.0, 6.0]]     # value at (mass 30, mach 1) is 4


def test_a_user_table_clamping_in_mach_is_counted(tmp_path, generated):
    cfg, mm, db = generated
    # a CFD damping table that stops at Mach 1.2: above it the lookup clamps, and says so
    over = AeroModel.from_config(cfg, mm, apply_overrides(db, [override_file(tmp_path, "cmq", -900.0, mach=(0.3, 0.8, 1.2))]))
    assert over.coefficients(1.5, 0.01, 0.0, 30.0, True).mach_clamped
    assert not over.coefficients(1.0, 0.01, 0.0, 30.0, True).mach_clamped
