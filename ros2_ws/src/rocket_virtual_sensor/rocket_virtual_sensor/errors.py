"""Error model of an inertial triad (accelerometer or gyro), IEEE Std 952 terms.

Per axis: white noise of density N (sigma = N sqrt(f_s) per sample), a turn-on bias drawn
once, a bias instability as a first-order Gauss-Markov process whose Allan-deviation peak is
the configured value B (for a Gauss-Markov process of variance s^2 and time tau the Allan
deviation peaks at about 0.617 s near T = 1.89 tau, so s = B / 0.617), a bias random walk,
a scale-factor and misalignment matrix, the gyro's g-sensitivity, then saturation at the
range (counted) and quantisation to the ADC's least significant bit.
"""
from __future__ import annotations

import math

import numpy as np


def gm_allan_peak_ratio() -> float:
    """max_T sigma_A(T) / s of a first-order Gauss-Markov process (independent of tau)."""
    x = np.linspace(0.05, 20.0, 20000)              # T / tau
    var = (2.0 / x) * (1.0 - (3.0 - 4.0 * np.exp(-x) + np.exp(-2.0 * x)) / (2.0 * x))
    return float(np.sqrt(var.max()))


GM_ALLAN_PEAK = gm_allan_peak_ratio()


LFILTER_FROM = 64               # samples per call above which the bias recursion runs in scipy's lfilter


class InertialTriad:
    """Three axes of one sensor type, sampled at ``rate_hz``.

    Parameters
    ----------
    cfg : InertialAxisCfg
    rate_hz : sample rate
    rng : numpy Generator of this triad (its draws: turn-on bias once, then per sample
        white noise, Gauss-Markov drive and random-walk drive, in that order)
    """

    def __init__(self, cfg, rate_hz: float, rng):
        self.cfg = cfg
        self.dt = 1.0 / rate_hz
        self.rng = rng
        self.sigma_white = cfg.noise_density * math.sqrt(rate_hz)
        self.phi = math.exp(-self.dt / cfg.bias_correlation_time_s)
        self.sigma_gm = cfg.bias_instability / GM_ALLAN_PEAK
        self.drive_gm = self.sigma_gm * math.sqrt(1.0 - self.phi ** 2)
        self.drive_rw = cfg.bias_random_walk * math.sqrt(self.dt)
        self.bias0 = rng.normal(0.0, 1.0, 3) * cfg.bias_turn_on_sigma
        # the Gauss-Markov state starts in its stationary distribution
        self._gm_zi = (rng.normal(0.0, 1.0, 3) * self.sigma_gm * self.phi)[None, :]
        self.bias_rw = np.zeros(3)
        sf = np.asarray(cfg.scale_factor_ppm) * 1e-6
        xy, xz, yz = np.asarray(cfg.misalignment_mrad) * 1e-3
        self.matrix = np.array([[1 + sf[0], xy, xz], [xy, 1 + sf[1], yz], [xz, yz, 1 + sf[2]]])
        self.lsb = 2.0 * cfg.range / 2 ** cfg.resolution_bits
        self.saturated = 0                          # samples with at least one axis at the range

    def bias(self, n, drive_gm=None, drive_rw=None):
        """(n, 3) bias of the next n samples (turn-on + Gauss-Markov + random walk); drive_gm, drive_rw:
        the (n, 3) unit normal draws of the two processes (drawn here, in that order, when not given)."""
        # first-order Gauss-Markov, y_k = x_k + z, z = phi y_k: scipy.signal.lfilter([1], [1, -phi]) with zi,
        # written out on floats for the few samples of a step (bit-identical; importing scipy.signal costs
        # 1.6 s of the node's start), lfilter itself for long records
        if drive_gm is None:
            drive_gm = self.rng.normal(0.0, 1.0, (n, 3))
        if drive_rw is None:
            drive_rw = self.rng.normal(0.0, 1.0, (n, 3))
        drive = drive_gm * self.drive_gm
        if n > LFILTER_FROM:
            from scipy.signal import lfilter
            gm, self._gm_zi = lfilter([1.0], [1.0, -self.phi], drive, axis=0, zi=self._gm_zi)
        else:
            phi = self.phi
            zx, zy, zz = self._gm_zi[0].tolist()
            rows = []
            for dx, dy, dz in drive.tolist():
                zx, zy, zz = dx + zx, dy + zy, dz + zz
                rows.append((zx, zy, zz))
                zx, zy, zz = phi * zx, phi * zy, phi * zz
            gm = np.array(rows)
            self._gm_zi = np.array([[zx, zy, zz]])
        rw = self.bias_rw + np.cumsum(drive_rw * self.drive_rw, axis=0)
        self.bias_rw = rw[-1]
        return self.bias0 + gm + rw

    def measure(self, truth, specific_force=None):
        """Readings (n, 3) of true values (n, 3); specific_force (n, 3) for the gyro's g-sensitivity."""
        truth = np.atleast_2d(truth)
        n = truth.shape[0]
        # per call: white noise, Gauss-Markov drive, random-walk drive, n x 3 each, in one draw (the same
        # numbers as three draws in that order)
        z = self.rng.normal(0.0, 1.0, (3, n, 3))
        y = truth @ self.matrix.T + self.bias(n, z[1], z[2]) + z[0] * self.sigma_white
        if specific_force is not None and self.cfg.g_sensitivity > 0:
            y = y + self.cfg.g_sensitivity * np.atleast_2d(specific_force)
        r = self.cfg.range
        q = np.clip(np.round(np.clip(y, -r, r) / self.lsb) * self.lsb, -r, r)
        sat = (np.abs(q) >= r).any(axis=1)          # an axis at full scale (as a recording shows it)
        self.saturated += int(np.count_nonzero(sat))
        return q, sat
