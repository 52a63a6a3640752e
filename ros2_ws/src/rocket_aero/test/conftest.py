"""Shared fixture: the default mission file and its mass model."""
from pathlib import Path

import pytest

from rocket_core.config import load_config
from rocket_dynamics.mass import MassModel
from rocket_dynamics.motor import load_motor

CONFIG = Path(__file__).resolve().parents[2] / "rocket_bringup" / "config" / "ad_astra_ii.yaml"


@pytest.fixture(scope="session")
def mission():
    """(MissionConfig, MassModel) of the Ad Astra II."""
    cfg = load_config(CONFIG)
    v = cfg.vehicle
    return cfg, MassModel(v, load_motor(cfg.resolve(v.motor.eng_file), cfg.resolve(v.motor.rse_file)))
