"""Sensor noise: same seed, same samples; a different seed, different samples; per-sample sigma = N sqrt(f_s)."""
import math

import numpy as np

from rocket_bringup.inprocess import Models


def imu_record(cfg, steps=2000):
    """The IMU's specific-force samples at rest on the rail (the navigation filter off: it does not touch them,
    and costs twice the IMU)."""
    s = cfg.sensors
    cfg = cfg.model_copy(update={"sensors": s.model_copy(update={
        "navigation": s.navigation.model_copy(update={"enabled": False})})})
    m = Models(cfg)
    vs = m.dynamics.observe(m.dynamics.initial_state())
    out = []
    for _ in range(steps):
        out.extend(s.linear_acceleration for s in m.sensor.step(vs).imu)
    return np.array(out)


def test_same_seed_same_samples_other_seed_other_samples(default_cfg):
    a, b = imu_record(default_cfg), imu_record(default_cfg)
    assert np.array_equal(a, b)
    other = default_cfg.model_copy(update={"mission": default_cfg.mission.model_copy(update={"seed": 7})})
    assert not np.array_equal(a, imu_record(other))


def test_white_noise_sigma_follows_the_density(default_cfg):
    rec = imu_record(default_cfg, 5000)[1:]
    acc = default_cfg.sensors.imu.accel
    sigma = acc.noise_density * math.sqrt(default_cfg.sensors.imu.rate_hz)
    lsb = 2 * acc.range / 2 ** acc.resolution_bits
    expected = math.sqrt(sigma ** 2 + lsb ** 2 / 12)      # white noise and quantisation
    # 20000 samples: the sample standard deviation within 2 % (its own sigma is 0.5 %)
    assert np.allclose(rec.std(axis=0), expected, rtol=0.02)
