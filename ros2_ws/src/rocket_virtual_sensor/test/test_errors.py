"""Inertial error model against IEEE Std 952 figures: Allan deviation, quantisation, saturation."""
import math

import allantools
import numpy as np
import pytest

from rocket_core.config_sensors import InertialAxisCfg
from rocket_virtual_sensor.errors import InertialTriad, gm_allan_peak_ratio


def test_gauss_markov_allan_peak_is_the_published_constant():
    # first-order Gauss-Markov: sigma_A peaks at about 0.6174 sigma near T = 1.89 tau
    assert gm_allan_peak_ratio() == pytest.approx(0.6174, abs=2e-4)


def test_allan_deviation_matches_the_noise_density_and_bias_instability():
    n_density, b_inst, fs = 6.9e-4, 4.0e-4, 50.0
    cfg = InertialAxisCfg(range=1e3, resolution_bits=32, noise_density=n_density, bias_instability=b_inst,
                          bias_correlation_time_s=20.0)
    triad = InertialTriad(cfg, fs, np.random.default_rng(11))
    y, _ = triad.measure(np.zeros((int(20000 * fs), 3)))       # 20000 s static record
    taus = np.array([1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 38.0, 50.0, 80.0, 150.0, 400.0])
    adev = []
    for axis in range(3):
        t2, ad, _, _ = allantools.oadev(y[:, axis], rate=fs, data_type="freq", taus=taus)
        adev.append(ad)
    adev = np.mean(adev, axis=0)
    # white noise: sigma_A(1 s) = N / sqrt(1 s)
    assert adev[0] == pytest.approx(n_density, rel=0.10)
    # bias instability: the floor of the curve (Gauss-Markov peak at 1.89 tau = 38 s)
    floor = adev[4:9].max()
    assert floor == pytest.approx(math.hypot(b_inst, n_density / math.sqrt(38.0)), rel=0.10)


def test_quantisation_and_saturation_at_the_range():
    cfg = InertialAxisCfg(range=156.9064, resolution_bits=16, noise_density=0.0)
    triad = InertialTriad(cfg, 400.0, np.random.default_rng(1))
    truth = np.array([[150.0, 0.1234567, -9.80665], [160.0, 0.0, 0.0], [-200.0, 0.0, 0.0]])
    y, sat = triad.measure(truth)
    lsb = 2 * 156.9064 / 2 ** 16
    assert np.allclose(y / lsb, np.round(y / lsb))                 # every reading is a whole number of LSB
    assert abs(y[0, 1] - 0.1234567) <= lsb / 2
    assert list(sat) == [False, True, True] and triad.saturated == 2
    assert y[1, 0] == pytest.approx(156.9064) and y[2, 0] == pytest.approx(-156.9064)


def test_scale_factor_and_misalignment_matrix():
    cfg = InertialAxisCfg(range=1e4, resolution_bits=32, noise_density=0.0, scale_factor_ppm=[5000.0, 0.0, 0.0],
                          misalignment_mrad=[8.0, 0.0, 0.0])
    y, _ = InertialTriad(cfg, 400.0, np.random.default_rng(1)).measure(np.array([[100.0, 0.0, 0.0]]))
    assert y[0, 0] == pytest.approx(100.5, abs=1e-5)     # (1 + 5000 ppm) f_x (32-bit LSB 4.7e-6)
    assert y[0, 1] == pytest.approx(0.8, abs=1e-5)       # 8 mrad of f_x on y


def test_the_per_step_bias_recursion_is_scipys_lfilter_bit_for_bit(monkeypatch):
    """The few samples of a step run the Gauss-Markov recursion written out; long records run
    scipy.signal.lfilter: the same numbers to the last bit, whichever path a call takes."""
    import rocket_virtual_sensor.errors as errors
    cfg = InertialAxisCfg(range=1e3, resolution_bits=32, noise_density=6.9e-4, bias_instability=4.0e-4,
                          bias_correlation_time_s=0.5)
    written, scipy_path = (InertialTriad(cfg, 400.0, np.random.default_rng(5)) for _ in range(2))
    a = np.concatenate([written.bias(4) for _ in range(200)])
    monkeypatch.setattr(errors, "LFILTER_FROM", 0)
    b = np.concatenate([scipy_path.bias(4) for _ in range(200)])
    assert np.array_equal(a, b) and np.std(a) > 0
