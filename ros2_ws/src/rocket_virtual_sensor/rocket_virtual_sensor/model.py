"""Virtual sensors from the true state: IMU, GNSS, barometer, magnetometer, ground truth.

IMU (REP-145, FLU): ``imu.rate_hz / exchange rate`` samples per exchange step at
t_k - dt + (i + 1) dt / n, the specific force and body rate linearly interpolated between
the published states k - 1 and k (the specific force of a state is the dynamics' mean over
its step, an IMU's delta-v / dt), moved to the IMU's station by the rotational terms
dw/dt x r + w x (w x r), then through the triads' error models (errors.py): scale factor,
misalignment, biases, noise, g-sensitivity, saturation (counted), quantisation.
Orientation is not reported (covariance[0] = -1).
GNSS: fixes at the configured rate from the true position and velocity with Gaussian noise;
cut by the export limits (altitude and speed, 'and' or 'or'), lost above a specific-force
level, back only after the reacquisition time once the conditions clear; stamped with the
measurement time (the time of validity, as a receiver's solution is) and published ``latency_s``
later (the recorder logs it at that sim time).
Barometer: the environment's static pressure through a first-order lag (exact discrete
update every step), noise, quantisation. Magnetometer: WMM2025 (pygeomag) at the true
position and configured date, rotated into the body, soft- and hard-iron, noise.
Ground truth: pose of the CG in the launch-site ENU frame ('map'), body FLU ('base_link').
TF (REP-105): ``map -> odom`` (identity: the truth does not drift) ``-> base_link`` (the truth) and
``base_link -> imu_link`` (the IMU's station relative to the CG, which moves along the axis as the
propellant burns: on /tf each step, not static, unless the IMU sits at the CG); the GNSS, barometer
and magnetometer are modelled at the CG (identity, static). The EKF's estimate is a tree of its
own under ``map``: ``map -> nav/odom`` (identity) ``-> nav/base_link`` at the navigation rate.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

from rocket_core import frames
from rocket_core.frames import WGS84_A, WGS84_E2
from rocket_core.rng import stream

from .errors import InertialTriad

STATUS_FIX, STATUS_NO_FIX = 0, -1


@dataclass(frozen=True)
class ImuSample:
    t: float
    frame_id: str
    angular_velocity: tuple        # rad/s, FLU
    linear_acceleration: tuple     # m/s^2 specific force, FLU
    gyro_variance: float
    accel_variance: float
    saturated: bool = False


@dataclass(frozen=True)
class GnssFix:
    t: float                       # when it is published: measurement time + latency
    t_measured: float              # the header stamp: time of validity
    frame_id: str
    latitude_deg: float
    longitude_deg: float
    altitude_m: float
    variance_enu: tuple
    status: int                    # sensor_msgs/NavSatStatus: 0 fix, -1 no fix
    velocity_enu: tuple = (math.nan, math.nan, math.nan)
    velocity_variance: float = math.nan


@dataclass(frozen=True)
class BaroSample:
    t: float
    frame_id: str
    pressure_pa: float
    variance: float


@dataclass(frozen=True)
class MagSample:
    t: float
    frame_id: str
    field_t: tuple                 # Tesla, FLU
    variance: float


@dataclass(frozen=True)
class TruthOdometry:
    t: float
    position_enu: tuple            # m, launch-site ENU ('map')
    orientation_flu_enu: tuple     # [w, x, y, z]
    velocity_flu: tuple            # m/s, Earth-relative, in base_link
    angular_velocity_flu: tuple    # rad/s, relative to the Earth, in base_link


@dataclass(frozen=True)
class NavOdometry:
    """A navigation solution in the ground truth's frames (nav_msgs/Odometry)."""

    t: float
    source: str
    position_enu: tuple
    orientation_flu_enu: tuple
    velocity_flu: tuple
    pose_covariance: tuple         # 6 x 6 row-major (x, y, z, rot x, rot y, rot z) in map (ENU)
    twist_covariance: tuple        # 6 x 6 row-major, in base_link
    angular_velocity_flu: tuple = (0.0, 0.0, 0.0)    # rad/s, relative to the Earth, in base_link


class LocalFrame:
    """The one place of the frame conversions: ECEF <-> launch-site ENU ('map'), body FRD/FLU.

    ENU axes: x east, y north, z up at the launch site (REP-103); body FLU (REP-103 base_link).
    """

    FRD_TO_FLU = np.diag([1.0, -1.0, -1.0])
    NED_TO_ENU = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])

    def __init__(self, lat0_rad, lon0_rad, h0_m):
        self.site = np.array(frames.geodetic_to_ecef(lat0_rad, lon0_rad, h0_m))
        self.c_en0 = np.array(frames.dcm_ned_to_ecef(lat0_rad, lon0_rad))      # NED -> ECEF
        self.c_enu_e = self.NED_TO_ENU @ self.c_en0.T                           # ECEF -> ENU

    def position_enu(self, p_ecef):
        return self.c_enu_e @ (np.asarray(p_ecef) - self.site)

    def orientation_flu_enu(self, c_be_flu):
        """Quaternion [w, x, y, z] of body FLU -> ENU from the FLU -> ECEF matrix."""
        return frames.dcm_to_quat(tuple(map(tuple, self.c_enu_e @ c_be_flu)))

    def odometry(self, est) -> NavOdometry:
        c = np.array(est.c_be).reshape(3, 3)
        v_body = c.T @ np.asarray(est.velocity_ecef)
        pose = np.full((6, 6), np.nan)
        twist = np.full((6, 6), np.nan)
        cov = np.array(est.cov_pv_ecef).reshape(6, 6)
        if not np.isnan(cov).any():
            r = self.c_enu_e
            pose = np.zeros((6, 6))
            pose[:3, :3] = r @ cov[:3, :3] @ r.T
            pose[3:, 3:] = r @ np.array(est.cov_att).reshape(3, 3) @ r.T
            twist = np.zeros((6, 6))
            twist[:3, :3] = c.T @ cov[3:, 3:] @ c
            twist[3:, 3:] = np.array(est.cov_omega).reshape(3, 3)
        return NavOdometry(est.t, est.source, tuple(self.position_enu(est.position_ecef)),
                           self.orientation_flu_enu(c), tuple(v_body), tuple(pose.ravel()), tuple(twist.ravel()),
                           tuple(est.omega_body))


@dataclass(frozen=True)
class SensorOutputs:
    imu: tuple                     # ImuSample per IMU sample of this step
    gnss: Optional[GnssFix]
    truth: TruthOdometry
    baro: Optional[BaroSample] = None
    mag: Optional[MagSample] = None
    nav: object = None             # rocket_virtual_sensor.navigation.NavEstimate (filter)
    dead_reckoning: object = None  # the same, IMU only
    tf: Optional[TransformSet] = None          # /tf of this step
    tf_static: Optional[TransformSet] = None   # /tf_static, at the first step only


FRAME_MAP, FRAME_ODOM, FRAME_BASE = "map", "odom", "base_link"
FRAME_NAV_ODOM, FRAME_NAV_BASE = "nav/odom", "nav/base_link"
_IDENTITY = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))


@dataclass(frozen=True)
class FrameTransform:
    parent: str
    child: str
    translation: tuple             # m, the child's origin in the parent frame
    rotation_xyzw: tuple           # the child's orientation in the parent frame (geometry_msgs order)


@dataclass(frozen=True)
class TransformSet:
    """The transforms of one tf2_msgs/TFMessage, all stamped t."""

    t: float
    transforms: tuple


def every_steps(rate_hz, dt):
    """Exchange steps per sample of a sensor or output at rate_hz (the config checks it is whole)."""
    return max(1, int(round(1.0 / (rate_hz * dt))))


class GnssReceiver:
    """Fix validity: export limits, loss of lock, reacquisition (state across epochs)."""

    def __init__(self, cfg):
        self.cfg = cfg
        self.bad = False
        self.clear_since = None
        self.outages = []              # [start, end] epoch times of no fix

    def valid(self, t, altitude, speed, specific_force) -> bool:
        lim = self.cfg.export_limits
        over_h, over_v = altitude > lim.altitude_m, speed > lim.speed_mps
        cut = (over_h and over_v) if lim.logic == "and" else (over_h or over_v)
        lost = specific_force > self.cfg.max_acceleration_mps2
        if cut or lost:
            if not self.bad:
                self.outages.append([t, None])
            self.bad, self.clear_since = True, None
            return False
        if self.bad:
            if self.clear_since is None:
                self.clear_since = t
            if t - self.clear_since + 1e-9 < self.cfg.reacquisition_s:
                return False
            self.bad = False
            self.outages[-1][1] = t
        return True


class SensorModel:
    """All virtual sensors of one mission (and the navigation filters when enabled).

    Parameters
    ----------
    sensors : the ``sensors`` section
    dt : exchange step [s]
    seed : mission seed (the sensors' random streams)
    launch : the ``launch`` section (the site: the local frame of the solutions)
    earth_omega : Earth's rotation rate [rad/s] (the gyros sense it)
    navigation : callable(first state, this model) -> Navigator (build_navigation), or None
    """

    @classmethod
    def from_config(cls, cfg, earth_omega: float, navigation=None) -> "SensorModel":
        return cls(cfg.sensors, cfg.mission.exchange_step_s, cfg.mission.seed, cfg.launch, earth_omega, navigation)

    def __init__(self, sensors, dt: float, seed: int, launch, earth_omega: float, navigation=None):
        s = sensors
        self.imu_cfg, self.gnss_cfg, self.baro_cfg, self.mag_cfg = s.imu, s.gnss, s.baro, s.mag
        self.dt = dt
        self.n_imu = int(round(s.imu.rate_hz * dt))
        self.accel = InertialTriad(s.imu.accel, s.imu.rate_hz, stream(seed, "virtual_sensor/accel"))
        self.gyro = InertialTriad(s.imu.gyro, s.imu.rate_hz, stream(seed, "virtual_sensor/gyro"))
        self.gnss_every = every_steps(s.gnss.rate_hz, dt)
        self.baro_every = every_steps(s.baro.rate_hz, dt)
        self.mag_every = every_steps(s.mag.rate_hz, dt)
        self.rng_gnss = stream(seed, "virtual_sensor/gnss")
        self.rng_baro = stream(seed, "virtual_sensor/baro")
        self.rng_mag = stream(seed, "virtual_sensor/mag")
        self.receiver = GnssReceiver(s.gnss)
        self.pending = []              # GNSS fixes waiting for their latency
        la = launch
        self.lat0, self.lon0 = math.radians(la.latitude_deg), math.radians(la.longitude_deg)
        self.local = LocalFrame(self.lat0, self.lon0, la.altitude_m)
        self.omega = earth_omega
        self.imu_station = s.imu.position_from_nose_m
        self.imu_radial = tuple(s.imu.radial_offset_m)
        self.prev = None
        self.baro_state = None
        self.mag_cache = (None, None)
        self.soft_iron = np.asarray(s.mag.soft_iron, dtype=float)
        self.hard_iron = np.asarray(s.mag.hard_iron_t, dtype=float)
        from pygeomag import GeoMag
        self.wmm = GeoMag(coefficients_file="wmm/WMM_2025.COF")
        self._make_navigation = navigation
        self.navigation = None         # built at the pad, from the first state
        self.static_sent = False

    # ------------------------------------------------------------------ IMU
    def _imu_truth(self, state):
        """(times (n,), specific force FLU (n, 3), rate FLU (n, 3)) of the IMU's samples of this step.

        Each sample is the mean over its own sub-interval, ending at its stamp. The specific force
        of a state is already its step's mean: the samples follow the slope from the previous step
        about that mean (so they integrate to the dynamics' delta-v exactly); the rate is linear
        between the two states.
        """
        prev = self.prev or state
        first = self.prev is None
        n = 1 if first else self.n_imu
        dt = self.dt
        w0, w1 = prev.omega_body, state.omega_body
        f0, f1 = prev.specific_force_body, state.specific_force_body
        station = self.imu_station
        if station is not None:
            ry, rz = self.imu_radial
            r0x, r1x = prev.x_cg - station, state.x_cg - station
        t, f, w = [], [], []
        for i in range(n):                 # plain floats: a few samples of 3-vectors (numpy costs more here)
            mid = (i + 0.5) / n
            t.append(state.t - dt * (1.0 - (i + 1) / n))
            if first:
                wx, wy, wz = w1
                fx, fy, fz = f1
            else:
                wx, wy, wz = (w0[0] + mid * (w1[0] - w0[0]), w0[1] + mid * (w1[1] - w0[1]),
                              w0[2] + mid * (w1[2] - w0[2]))
                s_ = mid - 0.5
                fx, fy, fz = f1[0] + s_ * (f1[0] - f0[0]), f1[1] + s_ * (f1[1] - f0[1]), f1[2] + s_ * (f1[2] - f0[2])
            if station is not None:
                # at the IMU's station: dw/dt x r + w x (w x r), r from the CG (FRD)
                rx = r0x + mid * (r1x - r0x)
                if first:
                    ax = ay = az = 0.0
                else:
                    ax, ay, az = (w1[0] - w0[0]) / dt, (w1[1] - w0[1]) / dt, (w1[2] - w0[2]) / dt
                cx, cy, cz = wy * rz - wz * ry, wz * rx - wx * rz, wx * ry - wy * rx      # w x r
                fx += (ay * rz - az * ry) + (wy * cz - wz * cy)
                fy += (az * rx - ax * rz) + (wz * cx - wx * cz)
                fz += (ax * ry - ay * rx) + (wx * cy - wy * cx)
            f.append((fx, -fy, -fz))       # FRD -> FLU
            w.append((wx, -wy, -wz))
        return np.array(t), np.array(f), np.array(w)

    def imu_samples(self, state):
        t, f, w = self._imu_truth(state)
        acc, sat = self.accel.measure(f)
        gyr, _ = self.gyro.measure(w, specific_force=f)
        va, vg = self.accel.sigma_white ** 2, self.gyro.sigma_white ** 2
        fid = self.imu_cfg.frame_id
        # Python floats (tolist): the navigation filters' per-sample arithmetic is plain Python
        return tuple(ImuSample(ti, fid, tuple(g), tuple(a), vg, va, si)
                     for ti, g, a, si in zip(t.tolist(), gyr.tolist(), acc.tolist(), sat.tolist()))

    # ------------------------------------------------------------------ GNSS
    def _gnss_measure(self, state):
        gc = self.gnss_cfg
        g = self.rng_gnss.standard_normal(6)
        speed = math.sqrt(sum(v * v for v in state.velocity_ned))
        f = math.sqrt(sum(v * v for v in state.specific_force_body))
        ok = self.receiver.valid(state.t, state.altitude_m, speed, f)
        t_pub = state.t + gc.latency_s
        if not ok:
            nan = math.nan
            return GnssFix(t_pub, state.t, gc.frame_id, nan, nan, nan, (nan, nan, nan), STATUS_NO_FIX)
        lat = math.radians(state.latitude_deg)
        sl = math.sin(lat)
        rn = WGS84_A / math.sqrt(1 - WGS84_E2 * sl * sl)
        rm = rn * (1 - WGS84_E2) / (1 - WGS84_E2 * sl * sl)
        h = state.altitude_m
        dn, de, du = gc.horizontal_sigma_m * g[0], gc.horizontal_sigma_m * g[1], gc.vertical_sigma_m * g[2]
        vn, ve, vd = state.velocity_ned
        sv = gc.velocity_sigma_mps
        return GnssFix(t_pub, state.t, gc.frame_id, state.latitude_deg + math.degrees(dn / (rm + h)),
                       state.longitude_deg + math.degrees(de / ((rn + h) * math.cos(lat))), h + du,
                       (gc.horizontal_sigma_m ** 2, gc.horizontal_sigma_m ** 2, gc.vertical_sigma_m ** 2), STATUS_FIX,
                       (ve + sv * g[3], vn + sv * g[4], -vd + sv * g[5]), sv * sv)

    # ------------------------------------------------------------------ baro, mag
    def _baro(self, state, env):
        """Static pressure through a first-order lag, advanced exactly for a pressure linear over the step."""
        bc = self.baro_cfg
        p = env.pressure
        if self.baro_state is None or bc.lag_s <= 0:
            self.baro_state = p
        else:
            a = math.exp(-self.dt / bc.lag_s)
            slope_tau = (p - self._baro_in) / self.dt * bc.lag_s
            self.baro_state = p - slope_tau + (self.baro_state - self._baro_in + slope_tau) * a
        self._baro_in = p
        if state.step % self.baro_every:
            return None
        y = self.baro_state + bc.noise_pa * self.rng_baro.standard_normal()
        if bc.resolution_pa > 0:
            y = round(y / bc.resolution_pa) * bc.resolution_pa
        return BaroSample(state.t, bc.frame_id, y, bc.noise_pa ** 2)

    def field_ned(self, lat_deg, lon_deg, alt_m):
        """WMM2025 field [T] in NED at a position (cached within 50 m of height and 1e-4 deg)."""
        key = (round(lat_deg, 4), round(lon_deg, 4), round(alt_m / 50.0))
        if self.mag_cache[0] != key:
            r = self.wmm.calculate(glat=lat_deg, glon=lon_deg, alt=alt_m / 1000.0, time=self.mag_cfg.date_decimal_year)
            self.mag_cache = (key, np.array([r.x, r.y, r.z]) * 1e-9)
        return self.mag_cache[1]

    def _mag(self, state):
        if state.step % self.mag_every:
            return None
        mc = self.mag_cfg
        b_ned = self.field_ned(state.latitude_deg, state.longitude_deg, state.altitude_m)
        b_frd = frames.rotate_t(frames.quat_to_dcm(state.q_body_to_ned), tuple(b_ned))
        b = np.array(frames.frd_to_flu(b_frd))
        y = self.soft_iron @ b + self.hard_iron + mc.noise_t * self.rng_mag.standard_normal(3)
        return MagSample(state.t, mc.frame_id, tuple(y), mc.noise_t ** 2)

    # ------------------------------------------------------------------ step
    def step(self, state, env=None) -> SensorOutputs:
        """Sensor samples for the published state of step k (draws noise in a fixed order)."""
        imu = self.imu_samples(state)
        if state.step % self.gnss_every == 0:
            self.pending.append(self._gnss_measure(state))
        gnss = None
        if self.pending and self.pending[0].t <= state.t + 1e-9:
            gnss = self.pending.pop(0)
        baro = self._baro(state, env) if env is not None else None
        mag = self._mag(state)
        self.prev = state
        nav = dr = None
        if self._make_navigation is not None:
            if self.navigation is None:
                self.navigation = self._make_navigation(state, self)
            nav, dr = self.navigation.step(state.step, state.t, imu, gnss, baro, mag)
        if nav is not None:
            nav, dr = self.local.odometry(nav), self.local.odometry(dr)
        truth = self.truth(state)
        first = not self.static_sent
        self.static_sent = True
        return SensorOutputs(imu, gnss, truth, baro, mag, nav, dr, self.transforms(state, truth, nav),
                             self.static_transforms(state.t) if first else None)

    # ------------------------------------------------------------------ TF
    def _imu_lever_flu(self, state) -> tuple:
        """The IMU's origin relative to the CG, FLU (the station is measured aft of the nose)."""
        ry, rz = self.imu_radial
        return (state.x_cg - self.imu_station, -ry, -rz)

    def transforms(self, state, truth: TruthOdometry, nav=None) -> TransformSet:
        """/tf of this step: the truth's odom -> base_link, the IMU's lever arm (when not at the CG) and,
        on a navigation step, the EKF's nav/odom -> nav/base_link."""
        w, x, y, z = truth.orientation_flu_enu
        out = [FrameTransform(FRAME_ODOM, FRAME_BASE, truth.position_enu, (x, y, z, w))]
        if self.imu_station is not None:
            out.append(FrameTransform(FRAME_BASE, self.imu_cfg.frame_id, self._imu_lever_flu(state), _IDENTITY[1]))
        if nav is not None:
            w, x, y, z = nav.orientation_flu_enu
            out.append(FrameTransform(FRAME_NAV_ODOM, FRAME_NAV_BASE, nav.position_enu, (x, y, z, w)))
        return TransformSet(state.t, tuple(out))

    def static_transforms(self, t: float) -> TransformSet:
        """/tf_static: the identities of the two trees' map -> odom, and the sensors modelled at the CG."""
        out = [FrameTransform(FRAME_MAP, FRAME_ODOM, *_IDENTITY)]
        if self._make_navigation is not None:
            out.append(FrameTransform(FRAME_MAP, FRAME_NAV_ODOM, *_IDENTITY))
        at_cg = [self.gnss_cfg.frame_id, self.baro_cfg.frame_id, self.mag_cfg.frame_id]
        if self.imu_station is None:
            at_cg.insert(0, self.imu_cfg.frame_id)
        out += [FrameTransform(FRAME_BASE, f, *_IDENTITY) for f in dict.fromkeys(at_cg)]
        return TransformSet(t, tuple(out))

    def truth(self, state) -> TruthOdometry:
        lf = self.local
        c_be = np.array(frames.quat_to_dcm(state.q_body_to_ecef)) @ LocalFrame.FRD_TO_FLU    # FLU -> ECEF
        w_e = c_be.T @ np.array([0.0, 0.0, self.omega])
        w_rel = np.array(frames.frd_to_flu(state.omega_body)) - w_e
        return TruthOdometry(state.t, tuple(lf.position_enu(state.position_ecef)), lf.orientation_flu_enu(c_be),
                             tuple(c_be.T @ np.asarray(state.velocity_ecef)), tuple(w_rel))
