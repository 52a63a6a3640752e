"""Derived mission files: a copy of a config with some fields changed (tests, benchmarks, Monte Carlo)."""
from __future__ import annotations

import copy
from pathlib import Path

import yaml


def _set(d: dict, dotted: str, value):
    keys = dotted.split(".")
    for k in keys[:-1]:
        d = d.setdefault(k, {})
    d[keys[-1]] = value


# every config field that names a file (dotted path; a list of files ends in '[]')
FILE_FIELDS = ("vehicle.motor.eng_file", "vehicle.motor.rse_file", "environment.sounding_file", "aero.database",
               "aero.override_files[]")


def _absolute(data: dict, base: Path):
    """Make every file field of a config mapping absolute against base (in place)."""
    def fix(name):
        if name is None or name == "generated" or Path(name).is_absolute():
            return name
        return str(base / name)
    for dotted in FILE_FIELDS:
        keys = dotted.rstrip("[]").split(".")
        d = data
        for k in keys[:-1]:
            d = d.get(k) if isinstance(d, dict) else None
            if d is None:
                break
        if not isinstance(d, dict) or keys[-1] not in d:
            continue
        v = d[keys[-1]]
        d[keys[-1]] = [fix(x) for x in v] if dotted.endswith("[]") and isinstance(v, list) else fix(v)


def derived_config(source: str | Path, out: str | Path, overrides: dict | None = None) -> Path:
    """Write `out` = `source` with dotted-key overrides; relative file names made absolute."""
    source = Path(source).resolve()
    data = copy.deepcopy(yaml.safe_load(source.read_text()))
    _absolute(data, source.parent)
    for k, v in (overrides or {}).items():
        _set(data, k, v)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(yaml.safe_dump(data, sort_keys=False))
    return out


def with_fields(cfg, section: str, **fields):
    """A validated copy of a MissionConfig with fields of one section replaced (in memory)."""
    from .config import config_from_dict
    data = cfg.model_dump()
    data[section].update(fields)
    return config_from_dict(data, base_dir=cfg.base_dir)
