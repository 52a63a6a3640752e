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


HOLD_S = 3.0


def _fly(cfg, hold: float, seconds: float, sensors: bool):
    """(states, sensor outputs) per step of a flight with a pad hold, in process."""
    from rocket_bringup.inprocess import run_inprocess
    c = cfg.model_copy(update={"mission": cfg.mission.model_copy(update={"pad_hold_s": hold,
                                                                         "max_time_s": hold + seconds})})
    states, outs, events = [], [], []

    def on_step(k, vs, env, aero, rec, sens, ev, *rest):
        states.append(vs)
        outs.append(sens)
        events.extend(ev)
    res = run_inprocess(c, on_step=on_step, sensors=sensors)
    return states, outs, res


def test_a_pad_hold_shifts_the_flight_in_time_and_changes_nothing_else(default_cfg):
    """The equations are written in the Earth-fixed frame, in which a vehicle at rest on the rail stays at rest
    and gravity does not depend on time: flown after a 3 s hold, the flight is the hold-free one 300 steps
    later (positions to 1e-6 m, the events 3 s later)."""
    ref, _, r0 = _fly(default_cfg, 0.0, 8.0, False)
    held, _, r1 = _fly(default_cfg, HOLD_S, 8.0, False)
    n = round(HOLD_S / default_cfg.mission.exchange_step_s)
    assert len(held) == len(ref) + n
    for a in held[:n + 1]:                                    # at rest until ignition
        assert a.position_ecef == held[0].position_ecef and a.thrust == 0.0 and a.phase == 0
    for a, b in zip(held[n:], ref):
        assert a.t == pytest.approx(b.t + HOLD_S, abs=1e-9)
        assert max(abs(x - y) for x, y in zip(a.position_ecef, b.position_ecef)) < 1e-6
        assert max(abs(x - y) for x, y in zip(a.velocity_ecef, b.velocity_ecef)) < 1e-7
        assert a.mass == pytest.approx(b.mass, abs=1e-9) and a.thrust == pytest.approx(b.thrust, abs=1e-6)
    e0 = {e.name: e.t for e in r0.events}
    e1 = {e.name: e.t for e in r1.events}
    assert set(e0) == set(e1) >= {"ignition", "rail_exit", "burnout"}
    for name in e0:
        assert e1[name] == pytest.approx(e0[name] + HOLD_S, abs=1e-9), name
    from rocket_core.results import format_summary, summarize
    s = summarize(r1)
    assert s.ignition_time_s == HOLD_S and "Ignition (after the pad hold)" in format_summary(s)


def _budget(axis, f_norm, n):
    """What the configured errors allow the mean of n samples at rest to differ from the truth by, per axis:
    3 sigma of the turn-on bias and of the bias instability, scale factor and cross-axis on the whole reading,
    4 sigma of the white noise over n samples (at the 400 Hz rate), half a quantisation step."""
    sigma = axis.noise_density * math.sqrt(400.0)
    lsb = 2 * axis.range / 2 ** axis.resolution_bits
    return [3 * axis.bias_turn_on_sigma + 3 * axis.bias_instability
            + (abs(s) * 1e-6 + sum(abs(m) for m in axis.misalignment_mrad) * 1e-3) * f_norm
            + 4 * sigma / math.sqrt(n) + lsb / 2 for s in axis.scale_factor_ppm]


def test_in_a_pad_hold_every_sensor_streams_at_rest(default_cfg):
    """3 s on the pad with the default sensors (errors on): the IMU's mean specific force is gravity (+g up:
    g sin 85 deg along the nose on the 85 deg rail) and its mean rate the Earth's rate, within what the
    configured bias, scale factor, cross-axis, noise and quantisation allow (the Earth's 7.3e-5 rad/s is far
    below the gyro's turn-on bias, 4.4e-3 rad/s, so the rate check bounds the errors, not the Earth's rate; the
    truth's rate is checked to round-off in the test above); GNSS, barometer and magnetometer stream at their
    rates; nothing moves."""
    from rocket_core.earth import normal_gravity
    states, outs, _ = _fly(default_cfg, HOLD_S, 0.0, True)
    assert len(states) == round(HOLD_S / default_cfg.mission.exchange_step_s) + 1
    vs = states[0]
    assert all(s.position_ecef == vs.position_ecef for s in states)
    imu = [x for o in outs for x in o.imu if x.t <= HOLD_S - 0.005]
    assert len(imu) >= 1150
    g = normal_gravity(math.radians(vs.latitude_deg), vs.altitude_m)
    c_bn = frames.quat_to_dcm(vs.q_body_to_ned)
    f_true = frames.frd_to_flu(frames.rotate_t(c_bn, (0.0, 0.0, -g)))        # +g up, in body FLU
    assert f_true[0] == pytest.approx(g * math.sin(math.radians(85.0)), rel=1e-8)    # the CG is 1 m up the rail
    w_ned = (7.292115e-5 * math.cos(math.radians(vs.latitude_deg)), 0.0,
             -7.292115e-5 * math.sin(math.radians(vs.latitude_deg)))         # Earth's rate in NED
    w_true = frames.frd_to_flu(frames.rotate_t(c_bn, w_ned))
    imu_cfg = default_cfg.sensors.imu
    for name, got, true, axis in (("accel", [x.linear_acceleration for x in imu], f_true, imu_cfg.accel),
                                  ("gyro", [x.angular_velocity for x in imu], w_true, imu_cfg.gyro)):
        budget = _budget(axis, math.sqrt(sum(c * c for c in true)), len(imu))
        if name == "gyro":              # the gyro's g-sensitivity: a rate error in proportion to the 1 g it feels
            budget = [b + axis.g_sensitivity * g for b in budget]
        for i in range(3):
            mean = sum(s[i] for s in got) / len(got)
            assert abs(mean - true[i]) <= budget[i], (name, i, mean, true[i], budget[i])
    rates = {"gnss": 10.0, "baro": 50.0, "mag": 50.0}
    for key, rate in rates.items():
        n = sum(getattr(o, key) is not None for o in outs)
        assert abs(n - rate * HOLD_S) <= 2, (key, n)
    fixes = [o.gnss for o in outs if o.gnss is not None and o.gnss.status == 0]
    assert len(fixes) >= 25
