"""Shared fixtures: the default mission file and derived copies."""
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_CONFIG = ROOT / "ros2_ws" / "src" / "rocket_bringup" / "config" / "ad_astra_ii.yaml"


@pytest.fixture(scope="session")
def default_config_path():
    return DEFAULT_CONFIG


@pytest.fixture(scope="session")
def default_cfg():
    from rocket_core.config import load_config
    return load_config(DEFAULT_CONFIG)


@pytest.fixture(scope="session")
def nominal_inprocess(default_cfg):
    """The default mission flown once in process (lockstep), shared by the tests. Without the virtual
    sensors and navigation: they do not act on the trajectory (the graph, which runs them, is compared
    against this flight to 1e-9) and cost three quarters of the run."""
    from rocket_bringup.inprocess import run_inprocess
    return run_inprocess(default_cfg, sensors=False)
