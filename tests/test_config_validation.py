"""A config that cannot be flown is refused before any node starts, naming field, value and range."""
import subprocess
import sys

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
