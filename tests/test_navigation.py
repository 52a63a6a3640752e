"""The nominal flight's sensor feed and navigation (in process; the graph gives the same bits).

Saturation and quantisation in the boost, the GNSS outage from the export limit, and the
model-aided EKF against IMU-only dead reckoning through it, with its covariance consistency.
"""
import math

import numpy as np
import pytest

from rocket_bringup.inprocess import Models
from rocket_bringup.nav_eval import live
from rocket_virtual_sensor import evaluation as ev


@pytest.fixture(scope="module")
def flight(default_cfg):
    """The nominal flight through the evaluation command's live path, with the samples the tests read,
    to 60 s: the boost, the GNSS outage (speed over 515 m/s) and its reacquisition, apogee (39 s) and
    the start of the descent (the rest of the descent, 237 s under the parachutes, would add four times the steps)."""
    from rocket_core.config_tools import with_fields
    default_cfg = with_fields(default_cfg, "mission", max_time_s=60.0)
    m = Models(default_cfg)
    rec = dict(speed=[], imu=[], gnss=[])

    def also(k, vs, env, aero, r, sens, events, el):
        rec["speed"].append((vs.t, math.sqrt(sum(v * v for v in vs.velocity_ned)), vs.altitude_m))
        for s in sens.imu:
            rec["imu"].append((s.t, s.saturated, *s.linear_acceleration))
        if sens.gnss is not None:
            rec["gnss"].append((sens.gnss.t, sens.gnss.t_measured, sens.gnss.status))
    rec["series"], result = live(default_cfg, m, also=also)
    return m, result, rec


def test_saturation_and_quantisation_show_in_the_boost(flight, default_cfg):
    m, res, rec = flight
    imu = np.array(rec["imu"])
    sat = imu[imu[:, 1] > 0]
    assert len(sat) > 0, "the +-16 g accelerometer must saturate during the O3400 boost"
    burnout = m.dynamics.motor.burn_time_s
    assert sat[:, 0].max() <= burnout and sat[:, 0].min() > 0.0
    assert res.imu_saturated_samples == len(sat) == m.sensor.accel.saturated
    acc = default_cfg.sensors.imu.accel
    lsb = 2 * acc.range / 2 ** acc.resolution_bits
    boost = imu[(imu[:, 0] > 0.5) & (imu[:, 0] < burnout), 2:]
    assert np.allclose(boost / lsb, np.round(boost / lsb), atol=1e-6)
    assert np.abs(boost).max() == pytest.approx(acc.range)


def test_gnss_outage_follows_the_export_limit_and_the_reacquisition_time(flight, default_cfg):
    m, _, rec = flight
    g = default_cfg.sensors.gnss
    sp = np.array(rec["speed"])
    fixes = np.array(rec["gnss"])
    epochs = fixes[:, 1]
    fast = sp[sp[:, 1] > g.export_limits.speed_mps, 0]
    assert sp[:, 2].max() < g.export_limits.altitude_m      # so 'or' logic is what cuts the fix
    first_over = epochs[epochs >= fast.min() - 1e-9].min()
    first_under = epochs[epochs > fast.max() + 1e-9].min()
    no_fix = epochs[fixes[:, 2] < 0]
    assert no_fix.min() == pytest.approx(first_over)
    assert no_fix.max() == pytest.approx(first_under + g.reacquisition_s - 1.0 / g.rate_hz)
    assert len(m.sensor.receiver.outages) == 1
    # published latency_s after the measurement (t), stamped with the measurement time
    assert np.allclose(fixes[:, 0] - fixes[:, 1], g.latency_s)


def test_ekf_beats_dead_reckoning_through_the_outage_and_is_consistent(flight):
    _, _, rec = flight
    truth, ekf, dr, outages, _ = rec["series"]
    rows = ev.summarize(ev.errors(truth, ekf), ev.errors(truth, dr), outages)
    o = rows["outages"][0]
    assert len(outages) == 1 and o["ratio"] >= 5.0, o
    # the position NEES stays inside the chi-square(3) 95 % interval for most of the flight
    assert rows["ekf"]["nees_fraction_in_95"] > 0.8
    # and the attitude's, with the covariance /nav/odom publishes (the magnetometer's installation error a
    # state: taken as white noise, 6.6 % of the samples were inside)
    assert rows["ekf"]["attitude_nees_fraction_in_95"] >= 0.85, rows["ekf"]
