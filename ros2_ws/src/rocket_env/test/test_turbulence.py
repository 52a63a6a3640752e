"""Von Karman turbulence: spectra and variances from long records, determinism, the 1-cosine gust."""
import math

import numpy as np
import pytest
from scipy.signal import lfilter, welch

from rocket_env.gust import one_minus_cosine
from rocket_env.turbulence import ZERO_STATE, VonKarman, psd_u, psd_vw, scales

DT = 0.01


def generator(seed=1, w20=7.716, pe=1e-3):
    return VonKarman(DT, w20, pe, 0.521, True)


def samples(g, seed, h, v, n):
    """n consecutive samples at constant conditions, the filter state carried from step to step."""
    z, rng, out = ZERO_STATE, np.random.default_rng(seed), []
    for _ in range(n):
        z, ts = g.step(z, rng, h, v)
        out.append(ts.velocity_body)
    return out


def long_record(h, v, key, n):
    g = generator()
    lengths, sig = scales(h, g.w20, g.pe)
    b, a = g.coefficients(lengths, sig, v)[key]
    x = np.random.default_rng(7).standard_normal(n) * math.sqrt(math.pi / DT)
    return lfilter(b, a, x)[20000:], lengths, sig


def test_stepwise_filter_equals_lfilter_for_constant_conditions():
    g = generator(seed=3)
    lengths, sig = scales(3000.0, g.w20, g.pe)
    c = g.coefficients(lengths, sig, 250.0)
    out = np.array(samples(g, 3, 3000.0, 250.0, 3000))
    noise = np.random.default_rng(3).standard_normal((3000, 4)) * math.sqrt(math.pi / DT)
    for i, key in enumerate("uvw"):
        # same recursion; a 3rd-order filter with poles near z = 1 amplifies round-off to ~1e-7
        np.testing.assert_allclose(out[:, i], lfilter(*c[key], noise[:, i]), rtol=1e-6, atol=1e-9)


@pytest.mark.parametrize("h,v", [(5000.0, 300.0), (300.0, 100.0)])
def test_spectra_and_variances_match_von_karman(h, v):
    for key, i in (("u", 0), ("v", 1), ("w", 2)):
        y, lengths, sig = long_record(h, v, key, 2 ** 24)
        sigma, length = sig[i], lengths[i]
        assert np.var(y) == pytest.approx(sigma ** 2, rel=0.05)
        f, s = welch(y, fs=1.0 / DT, nperseg=2 ** 17)
        omega, phi = 2 * math.pi * f, s / (2 * math.pi)          # one-sided, per rad/s
        ref = psd_u if key == "u" else psd_vw
        lc = length if key == "u" else 2 * length                  # MIL-F-8785C length of eqs 12, 14
        edges = np.geomspace(0.1, 10.0, 21) * v / lc
        for lo, hi in zip(edges[:-1], edges[1:]):
            sel = (omega >= lo) & (omega < hi)
            measured = phi[sel].mean()
            analytic = ref(omega[sel], sigma, length, v).mean()
            assert measured == pytest.approx(analytic, rel=0.15), (key, lo * lc / v)


def test_same_seed_same_sample_other_seed_other_sample():
    g = generator()
    r1, r2, r3 = (samples(g, seed, 1000.0, 200.0, 500) for seed in (5, 5, 6))
    assert r1 == r2 and r1 != r3
    # the generator keeps no state: the same filter state and stream position give the same sample
    z, ts = g.step(ZERO_STATE, np.random.default_rng(5), 1000.0, 200.0)
    assert ts.velocity_body == r1[0] and g.step(z, np.random.default_rng(9), 1000.0, 200.0)[1] != ts


def test_gain_fixes_are_the_rational_fits_variance_ratios():
    from rocket_env import turbulence as t
    assert t.GAIN_FIX_U == pytest.approx(1.0 / math.sqrt(t._variance_ratio(t._tf_u, 1.0)), rel=1e-12)
    assert t.GAIN_FIX_VW == pytest.approx(1.0 / math.sqrt(t._variance_ratio(t._tf_vw, 2.0)), rel=1e-12)


def test_low_altitude_scales_follow_mil_hdbk_1797():
    # physics-notes 1.4, W20 = 15 kt: h = 500 ft -> Lu = 944.66 ft, sigma_w = 2.532 ft/s, sigma_u = 3.130 ft/s
    (lu, lv, lw), (su, sv, sw) = scales(500 * 0.3048, 25.32 * 0.3048, 1e-3)
    assert lu / 0.3048 == pytest.approx(944.66, abs=0.01)
    assert (lv, lw) == pytest.approx((lu / 2, 250 * 0.3048))
    assert sw / 0.3048 == pytest.approx(2.532, abs=1e-3) and su / 0.3048 == pytest.approx(3.130, abs=1e-3)
    # above 2000 ft: 2500 / 1250 ft and the moderate (1e-3) table, 10.6 ft/s at 3750 ft
    (lu, lv, lw), (su, _, _) = scales(3750 * 0.3048, 7.0, 1e-3)
    assert (lu, lv, lw) == pytest.approx((762.0, 381.0, 381.0))
    assert su == pytest.approx(10.6 * 0.3048)


@pytest.mark.parametrize("length,amp", [(120.0, 3.5), (80.0, 3.0)])
def test_one_minus_cosine_gust_is_eq9(length, amp):
    assert one_minus_cosine(-1.0, length, amp) == 0.0
    assert one_minus_cosine(0.0, length, amp) == 0.0
    assert one_minus_cosine(length / 2, length, amp) == pytest.approx(amp / 2, abs=1e-15)
    assert one_minus_cosine(length, length, amp) == amp
    assert one_minus_cosine(2 * length, length, amp) == amp


@pytest.mark.parametrize("num,den", [((1.0, 0.0), (1.0, 0.4)), ((0.0, 2.0), (1.0, 0.3)),
                                     ((1.0, 0.25, 0.0), (1.0, 1.357, 0.1987)),
                                     ((1.0, 2.7478, 0.3398, 0.0), (1.0, 2.9958, 1.9754, 0.1539))])
def test_tustin_kernels_equal_scipy_bilinear(num, den):
    from scipy.signal import bilinear
    from rocket_env.turbulence import tustin1, tustin2, tustin3
    fn = {2: tustin1, 3: tustin2, 4: tustin3}[len(den)]
    b, a = fn(*num, *den, DT)
    bs, as_ = bilinear(num[::-1], den[::-1], fs=1.0 / DT)       # scipy: descending powers
    np.testing.assert_allclose(b, bs / as_[0] * 1.0, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(a, as_ / as_[0], rtol=1e-12, atol=1e-15)
