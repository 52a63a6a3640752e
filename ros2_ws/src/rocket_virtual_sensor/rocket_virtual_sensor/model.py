"""Virtual sensors: IMU and GNSS from the true state, and ground truth in REP-103 frames.

IMU: specific force (the dynamics' RK4-weighted mean over the last exchange step, i.e.
an IMU's delta-v / dt) and inertial body rate, FRD -> FLU, with white noise of the
configured density (sigma = density / sqrt(dt)). Orientation is not reported
(covariance[0] = -1, robot_localization's convention).
GNSS: geodetic fix at the configured rate with Gaussian horizontal and vertical noise
(metres, converted to degrees on the WGS-84 ellipsoid), diagonal covariance in ENU.
Ground truth: pose of the CG in the launch-site ENU frame ('map'), body FLU
('base_link'), velocity in base_link.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

from rocket_core import frames
from rocket_core.frames import WGS84_A, WGS84_E2
from rocket_core.rng import stream


@dataclass(frozen=True)
class ImuSample:
    t: float
    frame_id: str
    angular_velocity: tuple        # rad/s, FLU
    linear_acceleration: tuple     # m/s^2 specific force, FLU
    gyro_variance: float
    accel_variance: float


@dataclass(frozen=True)
class GnssFix:
    t: float
    frame_id: str
    latitude_deg: float
    longitude_deg: float
    altitude_m: float
    variance_enu: tuple
    status: int                    # sensor_msgs/NavSatStatus: 0 fix, -1 no fix


@dataclass(frozen=True)
class TruthOdometry:
    t: float
    position_enu: tuple            # m, launch-site ENU ('map')
    orientation_flu_enu: tuple     # [w, x, y, z]
    velocity_flu: tuple            # m/s, Earth-relative, in base_link
    angular_velocity_flu: tuple    # rad/s, relative to the Earth, in base_link


@dataclass(frozen=True)
class SensorOutputs:
    imu: ImuSample
    gnss: Optional[GnssFix]
    truth: TruthOdometry


class SensorModel:
    """IMU, GNSS and ground truth for one mission config."""

    def __init__(self, cfg, earth_omega: float):
        s = cfg.sensors
        self.imu_cfg, self.gnss_cfg = s.imu, s.gnss
        dt = cfg.mission.exchange_step_s
        self.sig_a = s.imu.accel_noise_density_mps2_per_rthz / math.sqrt(dt)
        self.sig_g = s.imu.gyro_noise_density_radps_per_rthz / math.sqrt(dt)
        self.gnss_every = int(round(1.0 / (s.gnss.rate_hz * dt)))
        self.rng_imu = stream(cfg.mission.seed, "virtual_sensor/imu")
        self.rng_gnss = stream(cfg.mission.seed, "virtual_sensor/gnss")
        la = cfg.launch
        self.lat0, self.lon0 = math.radians(la.latitude_deg), math.radians(la.longitude_deg)
        self.site = frames.geodetic_to_ecef(self.lat0, self.lon0, la.altitude_m)
        self.c_en0 = frames.dcm_ned_to_ecef(self.lat0, self.lon0)
        self.q_ecef_to_ned0 = frames.dcm_to_quat(frames.transpose(self.c_en0))
        self.omega = earth_omega

    def step(self, state) -> SensorOutputs:
        """Sensor samples at the published state of step k (draws noise in a fixed order)."""
        n = self.rng_imu.standard_normal(6)
        w = frames.frd_to_flu(state.omega_body)
        f = frames.frd_to_flu(state.specific_force_body)
        imu = ImuSample(state.t, self.imu_cfg.frame_id,
                        tuple(w[i] + self.sig_g * n[i] for i in range(3)),
                        tuple(f[i] + self.sig_a * n[3 + i] for i in range(3)),
                        self.sig_g ** 2, self.sig_a ** 2)
        gnss = None
        if state.step % self.gnss_every == 0:
            g = self.rng_gnss.standard_normal(3)
            gc = self.gnss_cfg
            lat = math.radians(state.latitude_deg)
            sl = math.sin(lat)
            rn = WGS84_A / math.sqrt(1 - WGS84_E2 * sl * sl)
            rm = rn * (1 - WGS84_E2) / (1 - WGS84_E2 * sl * sl)
            h = state.altitude_m
            dn, de, du = gc.horizontal_sigma_m * g[0], gc.horizontal_sigma_m * g[1], gc.vertical_sigma_m * g[2]
            gnss = GnssFix(state.t, gc.frame_id, state.latitude_deg + math.degrees(dn / (rm + h)),
                           state.longitude_deg + math.degrees(de / ((rn + h) * math.cos(lat))), h + du,
                           (gc.horizontal_sigma_m ** 2, gc.horizontal_sigma_m ** 2, gc.vertical_sigma_m ** 2), 0)
        return SensorOutputs(imu, gnss, self.truth(state))

    def truth(self, state) -> TruthOdometry:
        d = tuple(a - b for a, b in zip(state.position_ecef, self.site))
        ned = frames.rotate_t(self.c_en0, d)
        q_bn0 = frames.quat_mul(self.q_ecef_to_ned0, state.q_body_to_ecef)
        c_be = frames.quat_to_dcm(state.q_body_to_ecef)
        v_b = frames.rotate_t(c_be, state.velocity_ecef)
        w_e = frames.rotate_t(c_be, (0.0, 0.0, self.omega))
        w_rel = tuple(a - b for a, b in zip(state.omega_body, w_e))
        return TruthOdometry(state.t, frames.ned_to_enu(ned), frames.quat_frd_ned_to_flu_enu(q_bn0),
                             frames.frd_to_flu(v_b), frames.frd_to_flu(w_rel))
