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


def derived_config(source: str | Path, out: str | Path, overrides: dict | None = None) -> Path:
    """Write `out` = `source` with dotted-key overrides; relative file names made absolute."""
    source = Path(source).resolve()
    data = yaml.safe_load(source.read_text())
    data = copy.deepcopy(data)
    motor = data["vehicle"]["motor"]
    for key in ("eng_file", "rse_file"):
        if motor.get(key) and not Path(motor[key]).is_absolute():
            motor[key] = str(source.parent / motor[key])
    db = data.get("aero", {}).get("database", "generated")
    if db != "generated" and not Path(db).is_absolute():
        data["aero"]["database"] = str(source.parent / db)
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
