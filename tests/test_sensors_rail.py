"""Virtual IMU on the rail: specific force +g along local up, gyro reads Earth rate (noise off)."""
import math

import pytest

from rocket_core import frames
from rocket_core.earth import normal_gravity
from rocket_bringup.inprocess import Models


def test_imu_at_rest_on_the_rail_reads_plus_g_up_and_earth_rate(default_cfg):
    cfg = default_cfg.model_copy(update={"sensors": default_cfg.sensors.model_copy(update={
        "imu": default_cfg.sensors.imu.model_copy(update={"accel_noise_density_mps2_per_rthz": 0.0,
                                                          "gyro_noise_density_radps_per_rthz": 0.0})})})
    m = Models(cfg)
    s = m.dynamics.initial_state()
    vs = m.dynamics.observe(s)
    imu = m.sensor.step(vs).imu
    # local up expressed in body FLU: R_body->ned^T (0, 0, -1) in FRD, then FRD -> FLU
    c_bn = frames.quat_to_dcm(vs.q_body_to_ned)
    up_flu = frames.frd_to_flu(frames.rotate_t(c_bn, (0.0, 0.0, -1.0)))
    g = normal_gravity(math.radians(vs.latitude_deg), vs.altitude_m)
    f = imu.linear_acceleration
    norm = math.sqrt(sum(c * c for c in f))
    assert norm == pytest.approx(g, abs=2e-4)      # J2 + centrifugal vs normal gravity (physics-notes 8.2)
    assert sum(a * b for a, b in zip(f, up_flu)) / norm == pytest.approx(1.0, abs=1e-6)
    # 85 deg rail: the body x axis (nose) sees g sin(85 deg)
    assert f[0] == pytest.approx(g * math.sin(math.radians(85.0)), abs=1e-3)
    w = imu.angular_velocity
    assert math.sqrt(sum(c * c for c in w)) == pytest.approx(7.292115e-5, rel=1e-9)
