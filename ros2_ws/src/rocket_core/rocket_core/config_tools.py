"""Derived mission files: a copy of a config with some fields changed (tests, benchmarks, Monte Carlo)."""
from __future__ import annotations

import copy
from pathlib import Path

import yaml


class OverrideError(ValueError):
    """A dotted override that does not fit the config's shape (named, with what is accepted)."""


def _step(node, key: str, dotted: str, done: str, create: bool):
    """The child `key` of a mapping (created when missing and `create`) or of a list (an index)."""
    if isinstance(node, list):
        if not key.lstrip("-").isdigit() or not -len(node) <= int(key) < len(node):
            raise OverrideError(f"{dotted}: {done or 'the config'} is a list of {len(node)}; accepted an index "
                                f"0-{len(node) - 1} after it, got {key!r}")
        return int(key)
    if isinstance(node, dict):
        if create:
            node.setdefault(key, {})
        return key
    raise OverrideError(f"{dotted}: {done} is a value ({node!r}), not a section; there is no field {key!r} inside it")


def _set(d: dict, dotted: str, value):
    """Set a dotted field (list items by index: vehicle.components.3.mass_kg) in a parsed config."""
    keys = dotted.split(".")
    node, done = d, ""
    for k in keys[:-1]:
        node = node[_step(node, k, dotted, done, create=True)]
        done = f"{done}.{k}" if done else k
    node[_step(node, keys[-1], dotted, done, create=False)] = value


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
    from .config import read_yaml
    source = Path(source).resolve()
    data = copy.deepcopy(read_yaml(source, label="mission config "))
    _absolute(data, source.parent)
    for k, v in (overrides or {}).items():
        _set(data, k, v)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(yaml.safe_dump(data, sort_keys=False))
    return out


def with_fields(cfg, section: str, **fields):
    """A validated copy of a MissionConfig with fields of one section replaced (in memory)."""
    return with_sections(cfg, **{section: fields})


def with_sections(cfg, **sections):
    """A validated copy of a MissionConfig with fields of several sections replaced (in memory):
    ``with_sections(cfg, mission={"max_time_s": 42.0}, structure={"coupling": "none"})``."""
    from .config import config_from_dict
    data = cfg.model_dump()
    for section, fields in sections.items():
        data[section].update(fields)
    return config_from_dict(data, base_dir=cfg.base_dir)
