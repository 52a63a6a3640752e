"""Sensor noise: same seed, same samples; a different seed, different samples; sigma = density / sqrt(dt)."""
import math

import numpy as np

from rocket_bringup.inprocess import Models


def imu_record(cfg, n=2000):
    m = Models(cfg)
    vs = m.dynamics.observe(m.dynamics.initial_state())
    return np.array([m.sensor.step(vs).imu.linear_acceleration for _ in range(n)])


def test_same_seed_same_samples_other_seed_other_samples(default_cfg):
    a, b = imu_record(default_cfg), imu_record(default_cfg)
    assert np.array_equal(a, b)
    other = default_cfg.model_copy(update={"mission": default_cfg.mission.model_copy(update={"seed": 7})})
    assert not np.array_equal(a, imu_record(other))


def test_white_noise_sigma_follows_the_density(default_cfg):
    rec = imu_record(default_cfg, 20000)
    sigma = default_cfg.sensors.imu.accel_noise_density_mps2_per_rthz / math.sqrt(default_cfg.mission.exchange_step_s)
    # sample standard deviation of 20000 normal draws: within 2 % (its own sigma is 0.5 %)
    assert np.allclose(rec.std(axis=0), sigma, rtol=0.02)
