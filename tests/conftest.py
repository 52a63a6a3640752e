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


@pytest.fixture(scope="session")
def short_dataset(tmp_path_factory):
    """Flights 0 and 1 of a dataset of the default mission cut at 9 s with a 1 s pad hold, turbulence and gust on
    (the Table 6 dispersion), written by two Dask worker processes: (config, DatasetRun, folder). Flight 1's
    config is also flown through the graph (tests/test_graph.py)."""
    from rocket_bringup import dataset
    from rocket_core.config import load_config
    from rocket_core.config_tools import derived_config
    tmp = tmp_path_factory.mktemp("dataset")
    src = derived_config(DEFAULT_CONFIG, tmp / "short.yaml", {"mission.max_time_s": 9.0, "mission.name": "det",
                                                              "mission.pad_hold_s": 1.0,
                                                              "environment.turbulence.enabled": True,
                                                              "environment.gust.enabled": True})
    cfg = load_config(src)
    return cfg, dataset.write_dataset(cfg, 2, tmp / "ds", workers=2, progress=False), tmp


@pytest.hookimpl(tryfirst=True)     # before xdist reads the groups
def pytest_collection_modifyitems(items):
    """Under `pytest -n N --dist loadgroup` (make test) every test that starts the node graph runs on one worker,
    one after the other, as without xdist; the rest are shared out among the workers beside them."""
    for item in items:
        if item.get_closest_marker("graph"):
            item.add_marker(pytest.mark.xdist_group("graph"))
