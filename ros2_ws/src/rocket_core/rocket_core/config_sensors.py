"""The sensors section of the mission file: IMU, GNSS, barometer, magnetometer, navigation.

Every error parameter carries its unit in its name; the defaults of the Ad Astra II file
and the parts they come from are listed in rocket_virtual_sensor/README.md.
"""
from __future__ import annotations

from typing import List, Literal, Optional

from pydantic import Field, field_validator, model_validator

from .config_base import _Strict


def _vec3(v, name):
    if len(v) != 3:
        raise ValueError(f"{name} must have 3 values (x, y, z), got {len(v)}")
    return v


class InertialAxisCfg(_Strict):
    """Errors of one triad (accelerometer or gyro), the same model on each axis (IEEE Std 952 terms)."""

    range: float = Field(gt=0, le=1e5, description="full scale, +- [m/s^2 or rad/s]; readings saturate there")
    resolution_bits: int = Field(default=16, ge=4, le=32, description="ADC word over the full range (quantisation)")
    noise_density: float = Field(ge=0, le=1.0, description="white noise [m/s^2/sqrt(Hz) or rad/s/sqrt(Hz)]")
    bias_turn_on_sigma: float = Field(default=0.0, ge=0, le=1e3, description="1-sigma bias drawn at power-on [m/s^2 or rad/s]")
    bias_instability: float = Field(default=0.0, ge=0, le=1e3, description="Allan deviation floor [m/s^2 or rad/s]")
    bias_correlation_time_s: float = Field(default=100.0, gt=0, le=1e6, description="Gauss-Markov time of the instability")
    bias_random_walk: float = Field(default=0.0, ge=0, le=1e3, description="rate random walk [m/s^2/sqrt(s) or rad/s/sqrt(s)]")
    scale_factor_ppm: List[float] = Field(default_factory=lambda: [0.0, 0.0, 0.0], description="per axis")
    misalignment_mrad: List[float] = Field(default_factory=lambda: [0.0, 0.0, 0.0],
                                           description="cross-axis coupling (xy, xz, yz), symmetric small angles")
    g_sensitivity: float = Field(default=0.0, ge=0, le=1.0, description="gyro only: rad/s per m/s^2 of specific force")

    @field_validator("scale_factor_ppm", "misalignment_mrad")
    @classmethod
    def _three(cls, v, info):
        # a scale factor of 10 % or a cross-axis angle of 0.1 rad is already a broken part
        limit = {"scale_factor_ppm": 1e5, "misalignment_mrad": 100.0}[info.field_name]
        if any(abs(x) > limit for x in v):
            raise ValueError(f"{info.field_name} = {list(v)}: accepted -{limit:g} to {limit:g} per axis")
        return _vec3(v, info.field_name)

    @model_validator(mode="after")
    def _biases_within_range(self):
        for name in ("bias_turn_on_sigma", "bias_instability"):
            if getattr(self, name) > self.range:
                raise ValueError(f"{name} = {getattr(self, name):g} is larger than the full scale range = "
                                 f"{self.range:g}: accepted a bias below the range")
        return self


class ImuCfg(_Strict):
    frame_id: str = "imu_link"
    rate_hz: float = Field(default=400.0, gt=0, le=10000)
    position_from_nose_m: Optional[float] = Field(default=None, ge=0, le=50,
                                                  description="IMU station; default: at the CG (no lever arm)")
    radial_offset_m: List[float] = Field(default_factory=lambda: [0.0, 0.0], description="body (y, z) FRD offset")
    accel: InertialAxisCfg
    gyro: InertialAxisCfg


class ExportLimitCfg(_Strict):
    """The CoCom export limits a receiver applies (altitude and speed)."""

    altitude_m: float = Field(default=18000.0, gt=0)
    speed_mps: float = Field(default=515.0, gt=0)
    logic: Literal["and", "or"] = Field(default="or", description="cut the fix when both (and) / either (or) exceed")


class GnssCfg(_Strict):
    frame_id: str = "gnss_link"
    rate_hz: float = Field(gt=0, le=100)
    latency_s: float = Field(default=0.0, ge=0, le=2.0, description="published this long after the measurement, stamped with the measurement time")
    horizontal_sigma_m: float = Field(ge=0, le=1000)
    vertical_sigma_m: float = Field(ge=0, le=1000)
    velocity_sigma_mps: float = Field(default=0.1, ge=0, le=100)
    export_limits: ExportLimitCfg = ExportLimitCfg()
    max_acceleration_mps2: float = Field(default=1e9, gt=0, description="loss of lock above this specific force")
    reacquisition_s: float = Field(default=0.0, ge=0, le=600, description="no fix for this long after the limits clear")


class BaroCfg(_Strict):
    frame_id: str = "baro_link"
    rate_hz: float = Field(default=50.0, gt=0, le=1000)
    noise_pa: float = Field(default=0.0, ge=0, le=1e4)
    lag_s: float = Field(default=0.0, ge=0, le=10, description="first-order lag time constant")
    resolution_pa: float = Field(default=0.0, ge=0, le=1e3)


class MagCfg(_Strict):
    frame_id: str = "mag_link"
    rate_hz: float = Field(default=50.0, gt=0, le=1000)
    date_decimal_year: float = Field(default=2026.95, ge=2025.0, le=2030.0, description="WMM2025 validity 2025-2030")
    noise_t: float = Field(default=0.0, ge=0, le=1e-3, description="1-sigma per axis [T]")
    hard_iron_t: List[float] = Field(default_factory=lambda: [0.0, 0.0, 0.0])
    soft_iron: List[List[float]] = Field(default_factory=lambda: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])

    @field_validator("hard_iron_t")
    @classmethod
    def _three(cls, v):
        if any(abs(x) > 1e-3 for x in v):          # 1 mT: twenty times the Earth's field
            raise ValueError(f"hard_iron_t = {list(v)}: accepted -1e-3 to 1e-3 T per axis")
        return _vec3(v, "hard_iron_t")

    @field_validator("soft_iron")
    @classmethod
    def _matrix(cls, v):
        if len(v) != 3 or any(len(r) != 3 for r in v):
            raise ValueError("soft_iron must be a 3 x 3 matrix")
        if any(abs(x) > 10.0 for r in v for x in r):
            raise ValueError(f"soft_iron = {v}: accepted entries from -10 to 10 (1 on the diagonal: no distortion)")
        return v


class NavigationCfg(_Strict):
    enabled: bool = True
    rate_hz: float = Field(default=50.0, gt=0, le=1000, description="output rate of /nav/odom and /nav/dead_reckoning")
    use_baro: bool = True
    use_mag: bool = True
    use_model: bool = Field(default=True, description="the twin's thrust and drag replace saturated accelerometer axes")
    process_noise_scale: float = Field(default=3.0, gt=0, le=1000, description="inflates the IMU noise in the filter's Q")
    initial_attitude_sigma_deg: float = Field(default=0.2, gt=0, le=30)


class SensorsCfg(_Strict):
    imu: ImuCfg
    gnss: GnssCfg
    baro: BaroCfg = BaroCfg()
    mag: MagCfg = MagCfg()
    navigation: NavigationCfg = NavigationCfg()

    @model_validator(mode="after")
    def _ok(self):
        if len(self.imu.radial_offset_m) != 2:
            raise ValueError("imu.radial_offset_m must have 2 values (y, z)")
        if any(abs(v) > 5.0 for v in self.imu.radial_offset_m):
            raise ValueError(f"imu.radial_offset_m = {list(self.imu.radial_offset_m)}: accepted -5 to 5 m from the axis")
        return self
