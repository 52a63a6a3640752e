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
