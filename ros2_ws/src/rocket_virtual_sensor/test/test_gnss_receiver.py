"""GNSS receiver logic: CoCom export limits (and / or), loss of lock, reacquisition time."""
import pytest

from rocket_core.config_sensors import ExportLimitCfg, GnssCfg
from rocket_virtual_sensor.model import GnssReceiver


def fixes(logic, seq, reacq=1.0, max_acc=1e9):
    cfg = GnssCfg(rate_hz=10.0, horizontal_sigma_m=1.0, vertical_sigma_m=1.0, reacquisition_s=reacq,
                  max_acceleration_mps2=max_acc, export_limits=ExportLimitCfg(logic=logic))
    rx = GnssReceiver(cfg)
    return [rx.valid(t, h, v, a) for t, h, v, a in seq], rx


FAST_LOW = [(0.1 * k, 9000.0, 600.0 if 3 <= k < 6 else 300.0, 10.0) for k in range(25)]


def test_or_logic_cuts_on_speed_alone_and_reacquires_after_the_time():
    ok, rx = fixes("or", FAST_LOW)
    # speed over 515 m/s at epochs 3..5; below from epoch 6 (0.6 s); back 1.0 s later, at 1.6 s
    assert ok[:3] == [True] * 3 and not any(ok[3:16]) and all(ok[16:])
    assert rx.outages == [[pytest.approx(0.3), pytest.approx(1.6)]]


def test_and_logic_needs_both_limits():
    ok, rx = fixes("and", FAST_LOW)
    assert all(ok) and rx.outages == []
    high_fast = [(0.1 * k, 20000.0 if k >= 2 else 9000.0, 600.0, 10.0) for k in range(6)]
    ok, _ = fixes("and", high_fast)
    assert ok == [True, True, False, False, False, False]


def test_loss_of_lock_above_the_dynamics_limit():
    seq = [(0.1 * k, 100.0, 50.0, 50.0 if k < 2 else 300.0) for k in range(4)]
    ok, _ = fixes("or", seq, reacq=0.0, max_acc=200.0)
    assert ok == [True, True, False, False]
