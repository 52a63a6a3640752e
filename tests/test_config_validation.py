"""A config that cannot be flown is refused before any node starts, naming field, value and range."""
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from rocket_core.config import ConfigError, config_from_dict, load_config


def base(default_config_path):
    return yaml.safe_load(default_config_path.read_text())


def refuse(data, default_config_path) -> str:
    with pytest.raises(ConfigError) as exc:
        config_from_dict(data, "test.yaml", base_dir=str(default_config_path.parent))
    return str(exc.value)


def test_default_config_is_valid(default_config_path):
    cfg = load_config(default_config_path)
    assert cfg.launch.elevation_deg == 85.0


def test_missing_field_is_named(default_config_path):
    d = base(default_config_path)
    del d["launch"]["rail_length_m"]
    msg = refuse(d, default_config_path)
    assert "launch.rail_length_m: required field is missing" in msg


def test_wrong_unit_range_names_value_and_accepted_range(default_config_path):
    d = base(default_config_path)
    d["launch"]["elevation_deg"] = 1.48          # radians given where degrees are asked: still in range...
    config_from_dict(d, "t", str(default_config_path.parent))
    d["launch"]["elevation_deg"] = 95.0
    msg = refuse(d, default_config_path)
    assert "launch.elevation_deg = 95.0" in msg and "less than or equal to 90" in msg


def test_negative_mass_is_refused(default_config_path):
    d = base(default_config_path)
    d["vehicle"]["components"][3]["mass_kg"] = -4.4
    msg = refuse(d, default_config_path)
    assert "vehicle.components[3].mass_kg = -4.4" in msg and "greater than 0" in msg


def test_paper_table9_payload_inertia_is_impossible(default_config_path):
    d = base(default_config_path)
    payload = d["vehicle"]["components"][3]
    assert payload["name"] == "payload"
    payload["inertia_kgm2"] = [29.7025, 176.0418431, 176.0418431]    # Table 9 as printed
    msg = refuse(d, default_config_path)
    assert "vehicle.components[3]" in msg
    assert "Ixx) = 29.7025 kg m^2 is impossible for 4.4 kg" in msg
    payload["inertia_kgm2"] = [0.0065, 176.0418431, 176.0418431]
    msg = refuse(d, default_config_path)
    assert "= 176.042 kg m^2 is impossible for 4.4 kg inside a cylinder of length 0.65 m" in msg
    assert "a solid cylinder gives 0.158" in msg
    payload["inertia_kgm2"] = [0.0065, 0.17, 0.17]                    # what its dimensions give
    config_from_dict(d, "t", str(default_config_path.parent))


def test_unknown_field_and_bad_file_are_refused(default_config_path):
    d = base(default_config_path)
    d["launch"]["rail_lenght_m"] = 6.0
    assert "launch.rail_lenght_m: unknown field" in refuse(d, default_config_path)
    d = base(default_config_path)
    d["vehicle"]["motor"]["eng_file"] = "motors/missing.eng"
    assert "vehicle.motor.eng_file = 'motors/missing.eng': file not found" in refuse(d, default_config_path)


def test_cli_refuses_before_starting_any_node(tmp_path, default_config_path):
    d = base(default_config_path)
    d["vehicle"]["components"][3]["inertia_kgm2"] = [29.7025, 176.0418431, 176.0418431]
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(d))
    r = subprocess.run([sys.executable, "-m", "rocket_bringup.cli", "run", "--config", str(bad),
                        "--runs-dir", str(tmp_path / "runs")], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    assert "impossible for 4.4 kg" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "runs").exists()       # nothing started, nothing written


def test_bad_sounding_file_is_refused_at_load_naming_line_and_field(tmp_path, default_config_path):
    snd = tmp_path / "sonde.txt"
    snd.write_text("HGHT DRCT SKNT\n220 270 10\n1030 280\n")
    d = base(default_config_path)
    d["environment"]["sounding_file"] = str(snd)
    d["environment"]["wind"] = {"model": "sounding"}
    msg = refuse(d, default_config_path)
    assert "environment.sounding_file:" in msg and "sonde.txt:3: expected 3 fields" in msg


@pytest.mark.parametrize("structure,expect", [
    ({"basis_size": 2, "modes": 4}, "basis_size = 2 must be at least modes = 4"),
    ({"damping_ratio": 1.2}, "structure.damping_ratio = 1.2"),
    ({"coupling": "both"}, "structure.coupling = 'both'"),
    ({"joints": [{"position_from_nose_m": 3.5, "stiffness_nm_per_rad": 1e4}]},
     "structure.joints[0].position_from_nose_m = 3.5 m"),
    ({"model_update": {"targets_hz": [11.952], "parameters": ["joint_stiffness"]}},
     "fits joint_stiffness but structure.joints is empty"),
    ({"model_update": {"targets_hz": [40.0, 12.0], "parameters": ["modulus_scale"]}},
     "ascending order"),
])
def test_bad_structure_section_is_refused(default_config_path, structure, expect):
    d = base(default_config_path)
    d["structure"].update(structure)
    assert expect in refuse(d, default_config_path)


@pytest.mark.parametrize("fins,expect", [
    ({"section": "ogive"}, "vehicle.fins.section = 'ogive': Input should be 'flat_plate', 'airfoil', 'wedge', "
                           "'double_wedge' or 'hexagonal'"),
    ({"leading_edge": "airfoil"}, "'airfoil' is a cross-section now: section: airfoil"),
    ({"leading_edge": "sharp"}, "vehicle.fins.leading_edge = 'sharp': Input should be 'rounded' or 'square'"),
    ({"section": "hexagonal"}, "section hexagonal needs chamfer_chord_fraction"),
    ({"section": "hexagonal", "chamfer_chord_fraction": 0.7}, "chamfer_chord_fraction = 0.7"),
    ({"section": "wedge", "chamfer_chord_fraction": 0.2}, "chamfer_chord_fraction applies to section hexagonal"),
    ({"section": "airfoil", "trailing_edge": "square"}, "trailing_edge applies to section flat_plate only"),
    ({"leading_edge_radius_m": 0.001}, "leading_edge_radius_m applies to the sharp sections (airfoil, wedge"),
    ({"section": "wedge", "leading_edge_radius_m": 0.01}, "leading_edge_radius_m = 0.01 m is more than half the "
                                                          "fin's thickness_m"),
])
def test_a_fin_section_the_generator_cannot_represent_is_refused_naming_what_is_supported(default_config_path, fins,
                                                                                          expect):
    d = base(default_config_path)
    d["vehicle"]["fins"].pop("leading_edge")
    d["vehicle"]["fins"].update(fins)
    assert expect in refuse(d, default_config_path)


_L, _R = 0.695, 0.0655                      # the default mission's nose length and body radius [m]


@pytest.mark.parametrize("nose, expect", [
    ({"shape": "profile"}, "nose.shape = 'profile' needs nose.profile"),
    ({"shape": "conical", "profile": {"stations_m": [0, _L], "radii_m": [0, _R]}},
     "nose.profile is given with nose.shape = 'conical': accepted with shape 'profile' only"),
    ({"shape": "profile", "profile": {"stations_m": [0, 0.3, _L], "radii_m": [0, _R]}},
     "profile.stations_m has 3 values and profile.radii_m 2: accepted one radius per station"),
    ({"shape": "profile", "profile": {"stations_m": [0.01, 0.3, _L], "radii_m": [0, 0.03, _R]}},
     "profile.stations_m[0] = 0.01: accepted 0 (the tip)"),
    ({"shape": "profile", "profile": {"stations_m": [0, 0.3, 0.3, _L], "radii_m": [0, 0.03, 0.04, _R]}},
     "accepted strictly increasing stations"),
    ({"shape": "profile", "profile": {"stations_m": [0, 0.3, _L], "radii_m": [0.005, 0.03, _R]}},
     "profile.radii_m[0] = 0.005: accepted 0 (a pointed tip)"),
    ({"shape": "profile", "profile": {"stations_m": [0, 0.3, 0.5, _L], "radii_m": [0, 0.05, 0.04, _R]}},
     "accepted radii that never decrease from the tip to the base"),
    ({"shape": "profile", "profile": {"stations_m": [0, 0.3, 0.6], "radii_m": [0, 0.03, _R]}},
     "nose.profile.stations_m ends at 0.6 m: accepted the nose's length_m = 0.695 m"),
    ({"shape": "profile", "profile": {"stations_m": [0, 0.3, _L], "radii_m": [0, 0.03, 0.06]}},
     "nose.profile.radii_m ends at 0.06 m: accepted the body's radius, 0.0655 m"),
    ({"shape": "ogive"}, "vehicle.nose.shape = 'ogive': Input should be 'von_karman', 'tangent_ogive', 'conical' or "
                         "'profile'"),
])
def test_a_nose_profile_that_is_not_a_pointed_nose_meeting_the_body_is_refused(default_config_path, nose, expect):
    d = base(default_config_path)
    assert d["vehicle"]["nose"]["length_m"] == _L and d["vehicle"]["body"]["diameter_m"] == 2 * _R
    d["vehicle"]["nose"].update(nose)
    assert expect in refuse(d, default_config_path)


def test_a_nose_profile_meeting_the_body_is_accepted(default_config_path):
    d = base(default_config_path)
    d["vehicle"]["nose"].update(shape="profile", profile={"stations_m": [0, 0.2, 0.45, _L],
                                                          "radii_m": [0, 0.03, 0.055, _R]})
    cfg = config_from_dict(d, "t", str(default_config_path.parent))
    assert cfg.vehicle.nose.profile.radii_m[-1] == _R


def test_the_run_domain_comes_from_the_option_then_ros_domain_id_and_bad_values_are_refused():
    from rocket_bringup.launcher import resolve_domain
    assert resolve_domain(7, {"ROS_DOMAIN_ID": "42"}) == (7, "from --domain-id")
    assert resolve_domain(None, {"ROS_DOMAIN_ID": " 42 "}) == (42, "from ROS_DOMAIN_ID")
    d, where = resolve_domain(None, {})
    assert 10 <= d < 210 and where.startswith("chosen")
    for bad in ("abc", "233", "-1", "4.5"):
        with pytest.raises(ConfigError, match=f"ROS_DOMAIN_ID '{bad}': accepted an integer 0-232"):
            resolve_domain(None, {"ROS_DOMAIN_ID": bad})


def test_set_descends_into_lists_by_index_and_refuses_fields_inside_values(tmp_path, default_config_path):
    """--set vehicle.components.3.mass_kg=... sets the fourth component's mass; descending into a scalar or
    past a list's end is refused naming the field and what is accepted (it was a TypeError / AttributeError
    traceback)."""
    from rocket_core.config_tools import OverrideError, derived_config
    base = yaml.safe_load(default_config_path.read_text())
    out = derived_config(default_config_path, tmp_path / "c.yaml", {"vehicle.components.3.mass_kg": 1.25})
    got = yaml.safe_load(out.read_text())["vehicle"]["components"]
    assert got[3]["mass_kg"] == 1.25 and got[2] == base["vehicle"]["components"][2]
    n = len(base["vehicle"]["components"])
    for key, says in (("mission.name.x", "mission.name is a value ('ad_astra_ii_nominal'), not a section"),
                      ("vehicle.components.99.mass_kg", f"vehicle.components is a list of {n}; accepted an index 0-{n - 1}"),
                      ("vehicle.components.first.mass_kg", "got 'first'")):
        with pytest.raises(OverrideError, match=re.escape(says)):
            derived_config(default_config_path, tmp_path / "d.yaml", {key: 1})
    p = subprocess.run([sys.executable, "-m", "rocket_bringup.cli", "validate", "--set", "mission.name.x=1"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and "--set mission.name.x: mission.name is a value" in p.stderr
    assert "Traceback" not in p.stderr


def test_a_binary_or_duplicate_keyed_mission_file_is_refused_by_name(tmp_path):
    """A file that is not text, and a YAML file with a key given twice (PyYAML keeps the second silently),
    are refused naming the file, the byte or the key and both lines."""
    garbage = tmp_path / "garbage.yaml"
    garbage.write_bytes(bytes([0x89, 0xf5, 0x00, 0xff]) * 64)
    with pytest.raises(ConfigError, match=r"garbage.yaml: not a text file \(byte 0x89 at offset 0"):
        load_config(garbage)
    dup = tmp_path / "dup.yaml"
    dup.write_text("mission:\n  name: a\n  seed: 1\n  name: b\n")
    with pytest.raises(ConfigError, match=r"key 'name' is given twice in one mapping, at line 2 and at line 4"):
        load_config(dup)
    p = subprocess.run([sys.executable, "-m", "rocket_bringup.cli", "validate", "--config", str(garbage)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and "not a text file" in p.stderr and "Traceback" not in p.stderr


MOTORS = Path(__file__).parents[1] / "ros2_ws/src/rocket_bringup/config/motors"


def _broken_eng(tmp_path, body: str):
    p = tmp_path / "m.eng"
    header = "O3400 98 702 P 9.021 14.35 CTI\n"
    p.write_bytes(body if isinstance(body, bytes) else (header + body).encode())
    return p


@pytest.mark.parametrize("body,says", [
    ("0.0 0.0\n1.0 0.0\n2.0 0.0\n", "the thrust is zero at every point; accepted: a curve with thrust > 0"),
    ("0.0 10.0\n1.0 inf\n2.0 0.0\n", "m.eng:3: time and thrust must be finite numbers, got '1.0 inf'"),
    ("0.0 10.0\n1.0 nan\n2.0 0.0\n", "m.eng:3: time and thrust must be finite numbers"),
    (bytes([0xf5, 0x89, 0x00]) * 40, "not a text file (byte 0xf5 at offset 0 is not UTF-8)"),
])
def test_a_broken_motor_file_is_refused_naming_file_line_and_value(tmp_path, body, says):
    from rocket_dynamics.motor import MotorFileError, load_motor
    with pytest.raises(MotorFileError, match=re.escape(says)):
        load_motor(_broken_eng(tmp_path, body))


@pytest.mark.parametrize("edit,says", [
    (lambda s: s.replace(' m="', ' x="', 1), "<eng-data> point 1 has no m attribute"),
    (lambda s: s.replace(' m="', ' m="-', 2).replace(' m="-', ' m="', 1), "propellant mass m must be >= 0"),
])
def test_a_broken_rse_mass_column_is_refused(tmp_path, edit, says):
    from rocket_dynamics.motor import MotorFileError, load_motor
    rse = tmp_path / "m.rse"
    rse.write_text(edit((MOTORS / "Cesaroni_O3400-IM.rse").read_text()))
    with pytest.raises(MotorFileError, match=re.escape(says)):
        load_motor(MOTORS / "Cesaroni_O3400-IM.eng", rse)


def test_a_binary_sounding_and_an_override_with_a_list_of_axes_are_refused(tmp_path, default_config_path):
    """A radiosonde file of binary garbage and an aero override whose `axes` is a list (not a mapping) are
    refused naming the file and what is accepted (both were tracebacks)."""
    snd = tmp_path / "sonde.txt"
    snd.write_bytes(bytes([0x00, 0xc3, 0x28, 0xff]) * 100)
    d = base(default_config_path)
    d["environment"]["sounding_file"] = str(snd)
    d["environment"]["wind"] = {"model": "sounding"}
    msg = refuse(d, default_config_path)
    assert "sonde.txt: not a text file (byte 0xc3 at offset 1 is not UTF-8)" in msg
    from rocket_aero.database import AeroDatabaseError
    from rocket_aero.dbfile import load_tables
    over = tmp_path / "over.yaml"
    from rocket_aero.dbfile import FORMAT
    over.write_text(f"format: {FORMAT}\nreference: {{area_m2: 0.03, length_m: 0.2}}\n"
                    "coefficients:\n  cn:\n    axes: [mach, incidence_deg]\n    data: [[0.4]]\n")
    with pytest.raises(AeroDatabaseError, match=r"coefficient 'cn': 'axes' is a list; accepted a mapping"):
        load_tables(over)


def _wind_table(d, altitude):
    d["environment"]["wind"] = {"model": "table", "altitude_m": altitude, "speed_table_mps": [3.0, 8.0],
                                "from_direction_table_deg": [270.0, 280.0]}


@pytest.mark.parametrize("edit,says", [
    (lambda d: d["sensors"]["imu"]["accel"].update(range=1e30),
     "sensors.imu.accel.range = 1e+30: Input should be less than or equal to 100000"),
    (lambda d: d["sensors"]["imu"]["gyro"].update(bias_turn_on_sigma=1e30),
     "sensors.imu.gyro.bias_turn_on_sigma = 1e+30: Input should be less than or equal to 1000"),
    (lambda d: d["sensors"]["imu"]["gyro"].update(bias_instability=100.0),
     "bias_instability = 100 is larger than the full scale range"),
    (lambda d: d["sensors"]["imu"]["accel"].update(scale_factor_ppm=[float("nan"), 0.0, 0.0]),
     "sensors.imu.accel.scale_factor_ppm[0] = nan: Input should be a finite number"),
    (lambda d: d["sensors"]["imu"]["accel"].update(misalignment_mrad=[0.0, 500.0, 0.0]),
     "misalignment_mrad = [0.0, 500.0, 0.0]: accepted -100 to 100 per axis"),
    (lambda d: d["sensors"]["mag"].update(soft_iron=[[float("nan"), 0, 0], [0, 1, 0], [0, 0, 1]]),
     "sensors.mag.soft_iron[0][0] = nan: Input should be a finite number"),
    (lambda d: d["sensors"]["mag"].update(hard_iron_t=[0.0, 0.0, 1.0]),
     "hard_iron_t = [0.0, 0.0, 1.0]: accepted -1e-03 to 1e-03 T per axis".replace("-1e-03 to 1e-03", "-1e-3 to 1e-3")),
    (lambda d: _wind_table(d, [0.0, float("nan")]),
     "environment.wind.altitude_m[1] = nan: Input should be a finite number"),
    (lambda d: d["launch"].update(elevation_deg=float("inf")), "launch.elevation_deg = inf: Input should be a finite number"),
])
def test_non_finite_and_absurd_sensor_and_wind_values_are_refused_at_load(default_config_path, edit, says):
    """What made the sensor or aero node exit mid-start (a 1e30 range or bias, a NaN scale factor or soft-iron
    entry, a NaN in a wind table) is refused at load, naming the field and what is accepted."""
    d = base(default_config_path)
    edit(d)
    assert says in refuse(d, default_config_path)


# ---------------------------------------------------------------------------- physical plausibility
def _validate(tmp_path, overrides, files=None):
    from rocket_core.config_tools import derived_config
    for name, text in (files or {}).items():
        (tmp_path / name).write_text(text)
    cfg = derived_config(Path(__file__).parents[1] / "ros2_ws/src/rocket_bringup/config/ad_astra_ii.yaml",
                         tmp_path / "m.yaml", overrides)
    return subprocess.run([sys.executable, "-m", "rocket_bringup.cli", "validate", "--config", str(cfg)],
                          capture_output=True, text=True, timeout=120)


def test_a_vehicle_too_heavy_for_its_motor_is_refused_before_any_node_starts(tmp_path):
    """The O3400's peak thrust (about 4.4 kN) against a 500 kg payload on an 85 deg rail: thrust / weight along
    the rail below 1 at every instant of the burn, refused with the ratio and the forces."""
    p = _validate(tmp_path, {"vehicle.components.3.mass_kg": 500.0})
    assert p.returncode == 2 and "Traceback" not in p.stderr
    assert "the motor's thrust never exceeds the weight along the rail" in p.stderr
    ratio = float(re.search(r"at most ([0-9.]+)", p.stderr).group(1))
    assert 0.5 < ratio < 1.0          # ~4.4 kN / ((500 + 40) kg * 9.81 * sin 85 deg) = 0.83


def test_negative_drag_in_an_override_is_refused_naming_mach_and_power(tmp_path):
    import math as _m
    doc = {"format": "", "reference": {"area_m2": _m.pi * 0.131 ** 2 / 4, "length_m": 0.131},
           "coefficients": {"ca_off": {"axes": {"mach": [0.0, 1.0, 3.0], "incidence_deg": [0.0, 10.0]},
                                       "data": [[-0.3, -0.2], [-0.4, -0.3], [-0.3, -0.2]]}}}
    from rocket_aero.dbfile import FORMAT
    doc["format"] = FORMAT
    p = _validate(tmp_path, {"aero.override_files": [str(tmp_path / "neg.yaml")]},
                  {"neg.yaml": yaml.safe_dump(doc, sort_keys=False)})
    assert p.returncode == 2 and "Traceback" not in p.stderr, p.stderr
    assert "zero-lift axial force coefficient C_A = -0.3" in p.stderr and "power off" in p.stderr


def test_fins_moved_forward_give_a_warning_of_negative_static_margin(tmp_path):
    """Fins at the nose (root leading edge 0.3 m aft of the tip): the centre of pressure ahead of the CG. The
    mission is valid physics (it tumbles), so it is flown, with a warning printed and kept in the summary."""
    p = _validate(tmp_path, {"vehicle.fins.root_leading_edge_from_nose_m": 0.3})
    assert p.returncode == 0, p.stderr
    assert "warning: statically unstable at lift-off: static margin -" in p.stderr
    assert "1 warning(s)" in p.stdout or "2 warning(s)" in p.stdout


def test_the_summary_warns_of_a_slow_rail_exit_and_of_a_vehicle_that_never_flew():
    from types import SimpleNamespace
    import numpy as np
    from rocket_core.results import MIN_RAIL_EXIT_SPEED_MPS, format_summary, summarize
    from rocket_core.types import FlightEvent
    t = np.linspace(0.0, 10.0, 11)
    z = np.zeros_like(t)

    def flight(events, h):
        return SimpleNamespace(t=t, height_agl_m=h, latitude_deg=z, longitude_deg=z, speed_mps=z, mach=z,
                               dynamic_pressure_pa=z, alpha_rad=z, beta_rad=z, events=events, mach_clamped_steps=0,
                               imu_saturated_samples=-1, real_time_factor=0.0, late_steps=-1, max_lateness_s=np.nan)
    s = summarize(flight([], np.full_like(t, 0.4)))
    assert s.warnings[0].startswith("the vehicle never flew") and "WARNING: the vehicle never flew" in format_summary(s)
    slow = [FlightEvent("rail_exit", 0.9, 90, MIN_RAIL_EXIT_SPEED_MPS - 3.0, "dynamics", ())]
    s = summarize(flight(slow, np.linspace(0.0, 300.0, 11)))
    assert len(s.warnings) == 1 and "rail exit at 12.0 m/s, below the 15 m/s" in s.warnings[0]
    ok = [FlightEvent("rail_exit", 0.3, 30, 31.0, "dynamics", ())]
    assert summarize(flight(ok, np.linspace(0.0, 300.0, 11))).warnings == ()


def test_a_vehicle_that_never_leaves_the_rail_ends_the_flight_after_the_burn(tmp_path):
    """A 420 kg payload: thrust above the weight along the rail for part of the burn (so not refused), too
    little impulse to travel the 6 m rail. The flight ends RAIL_GRACE_S after the burn, not at max_time_s,
    with an outcome that says so, and the summary says the vehicle never flew."""
    from rocket_bringup.inprocess import run_inprocess
    from rocket_core.config_tools import derived_config
    from rocket_core.results import summarize
    from rocket_dynamics.model import RAIL_GRACE_S, DynamicsModel
    cfg = load_config(derived_config(Path(__file__).parents[1] / "ros2_ws/src/rocket_bringup/config/ad_astra_ii.yaml",
                                     tmp_path / "heavy.yaml", {"vehicle.components.3.mass_kg": 420.0}))
    res = run_inprocess(cfg, sensors=False)
    burn = 6.322                                     # the O3400 Imax curve's last point (Cesaroni .eng)
    assert res.t[-1] == pytest.approx(burn + RAIL_GRACE_S, abs=0.011) and res.t[-1] < cfg.mission.max_time_s
    assert DynamicsModel.failed(res.outcome) and res.outcome.startswith("the vehicle never left the rail")
    assert "rail_exit" not in {e.name for e in res.events}
    assert summarize(res).warnings[0].startswith("the vehicle never flew")


# ---------------------------------------------------------------------------- property test over the schema
def _leaves(d, path=()):
    if isinstance(d, dict):
        for k, v in d.items():
            yield from _leaves(v, path + (k,))
    elif isinstance(d, list) and d and isinstance(d[0], (dict, list)):
        for i, v in enumerate(d):
            yield from _leaves(v, path + (i,))
    else:
        yield path


_DEFAULT = yaml.safe_load((Path(__file__).parents[1] / "ros2_ws/src/rocket_bringup/config/ad_astra_ii.yaml").read_text())
_LEAVES = sorted(set(_leaves(_DEFAULT)), key=str)


def _mutations():
    from hypothesis import strategies as st
    values = st.one_of(st.none(), st.text(max_size=4), st.integers(-10 ** 9, 10 ** 9), st.floats(), st.booleans(),
                       st.lists(st.floats(-1e3, 1e3), max_size=4), st.just([]), st.just({}))
    return st.tuples(st.sampled_from(_LEAVES), values)


def test_random_mutations_of_the_default_mission_are_refused_by_field_or_fly(default_config_path):
    """Any one field of the default mission replaced by a value of another type or range (hypothesis, a fixed
    sequence of 60 cases): either the load refuses it with a ConfigError naming the field, or the preflight
    refuses it (ConfigError), or it flies (0.3 s in process with the sensors: the models the nodes build from
    the same file, so no node fails on it after start). Never another exception."""
    import copy
    from hypothesis import HealthCheck, given, settings
    from rocket_bringup.inprocess import run_inprocess
    from rocket_bringup.launcher import preflight
    outcomes = {"refused at load": 0, "refused in preflight": 0, "flown": 0}

    @settings(max_examples=60, deadline=None, derandomize=True, database=None,
              suppress_health_check=list(HealthCheck))
    @given(_mutations())
    def case(mutation):
        path, value = mutation
        d = copy.deepcopy(_DEFAULT)
        d["mission"]["max_time_s"] = 0.3
        node = d
        for k in path[:-1]:
            node = node[k]
        node[path[-1]] = value
        try:
            cfg = config_from_dict(d, "m.yaml", base_dir=str(default_config_path.parent))
        except ConfigError as exc:
            names = [str(k) for k in path if not isinstance(k, int)]
            assert any(n in str(exc) for n in names[-2:]), (path, value, str(exc))
            outcomes["refused at load"] += 1
            return
        try:
            models = preflight(cfg)
        except ConfigError:
            outcomes["refused in preflight"] += 1
            return
        res = run_inprocess(cfg, models=models)
        assert len(res.t) >= 1
        outcomes["flown"] += 1
    case()
    assert outcomes["refused at load"] > 0 and outcomes["flown"] > 0, outcomes


@pytest.mark.parametrize("args,says", [
    (["--loss", "0.05"], "--loss, --bandwidth and --partition are faults between hosts; accepted: with --hosts"),
    (["--hosts", "--partition", "aero"], "--partition 'aero': accepted: NODE@START+DURATION in seconds"),
    (["--hosts", "--partition", "wings@1+2"], "NODE one of dynamics, environment, aero, recovery"),
    (["--hosts", "--loss", "1.5"], "1.5: accepted a number in (0, 1)"),
])
def test_bad_fault_options_are_refused_before_anything_starts(tmp_path, capsys, args, says):
    from rocket_bringup.cli import main
    try:
        code = main(["run", "--runs-dir", str(tmp_path / "runs"), *args])
    except SystemExit as exc:          # argparse's own refusal of a value
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2, err
    assert says in err and "Traceback" not in err
    assert not (tmp_path / "runs").exists()
