"""Shared fixture: the default mission file and its mass model."""
from pathlib import Path

import pytest

from rocket_core.config import load_config
from rocket_dynamics.mass import MassModel

CONFIG = Path(__file__).resolve().parents[2] / "rocket_bringup" / "config" / "ad_astra_ii.yaml"


@pytest.fixture(scope="session")
def mission():
    """(MissionConfig, MassModel) of the Ad Astra II."""
    cfg = load_config(CONFIG)
    return cfg, MassModel.from_config(cfg)
