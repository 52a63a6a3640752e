"""Virtual IMU on the rail: specific force +g along local up, gyro reads Earth rate (errors off)."""
import math

import pytest

from rocket_core import frames
from rocket_core.earth import normal_gravity
from rocket_bringup.inprocess import Models


def errors_off(cfg):
    def quiet(axis):
        return axis.model_copy(update=dict(noise_density=0.0, bias_turn_on_sigma=0.0, bias_instability=0.0,
                                           bias_random_walk=0.0, scale_factor_ppm=[0.0] * 3,
                                           misalignment_mrad=[0.0] * 3, g_sensitivity=0.0, resolution_bits=32))
    imu = cfg.sensors.imu.model_copy(update={"accel": quiet(cfg.sensors.imu.accel), "gyro": quiet(cfg.sensors.imu.gyro)})
    return cfg.model_copy(update={"sensors": cfg.sensors.model_copy(update={"imu": imu})})


def test_imu_at_rest_on_the_rail_reads_plus_g_up_and_earth_rate(default_cfg):
    m = Models(errors_off(default_cfg))
    s = m.dynamics.initial_state()
    vs = m.dynamics.observe(s)
    imu = m.sensor.step(vs).imu[-1]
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
    lsb = 2 * default_cfg.sensors.imu.gyro.range / 2 ** 32        # the 32-bit quantisation left on
    assert math.sqrt(sum(c * c for c in w)) == pytest.approx(7.292115e-5, abs=2 * lsb)
