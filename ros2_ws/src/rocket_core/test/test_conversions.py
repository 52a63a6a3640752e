"""Conversions are exact for float64: model data -> CDR bytes -> model data, and rclpy reads the same fields.

Each round trip also goes through rclpy's own deserialisation and serialisation (the bytes an
ordinary rclpy publisher would send), so a field put in the wrong place fails here.
"""
import math

from rclpy.serialization import deserialize_message, serialize_message
from rocket_msgs.msg import AeroelasticState, AeroLoads, Environment, FlightEvent, RecoveryLoads, RocketState, StepAck

from rocket_core.loadmodel import AeroCoefficients, ParachuteLoad
from rocket_core.ros import conversions as cv
from rocket_core.types import AeroOutput, EnvironmentSample, RecoveryOutput, VehicleState

DT = 0.01


def _roundtrip(data: bytes, codec):
    """Our bytes -> an rclpy message -> rclpy's bytes -> flat values."""
    return codec.decode(serialize_message(deserialize_message(data, codec.cls)))


def test_state_round_trip_is_bit_exact():
    k = 1234
    s = VehicleState(k * DT, k, (1.0e6 / 3, -2.0 / 7, 5.1e6 + 0.1), (0.1, 1 / 3, -7.7), (0.5, 0.5, 0.5, 0.5),
                     (1e-5, 2.0 / 3, -0.3), -36.85, 143.75, 1234.5678, 1014.5678, (1.0, 2.0, -3.0),
                     (0.7, 0.1, 0.7, 0.1), (0.0, 0.0, 9.79), 33.52, 2.0965, (0.14, 14.2, 14.2), 4698.6,
                     (4698.6, 0.0, 0.0), (140.0, 0.01, -0.02), 2)
    assert cv.state_from_values(_roundtrip(cv.state_to_cdr(s), cv.STATE), DT) == s
    m = deserialize_message(cv.state_to_cdr(s), RocketState)
    assert (m.header.frame_id, m.step, m.phase, m.mass_kg, m.height_agl_m) == ("ecef", k, 2, 33.52, 1014.5678)
    assert list(m.quaternion_body_to_ned) == [0.7, 0.1, 0.7, 0.1] and m.thrust_force_body_frd_n[0] == 4698.6
    assert list(m.specific_force_body_frd_mps2) == [140.0, 0.01, -0.02] and m.inertia_body_kgm2[1] == 14.2


def test_loads_and_environment_round_trip_is_bit_exact():
    k = 77
    e = EnvironmentSample(k * DT, k, 281.651, 89876.1, 1.1117, 336.43, 1.7579e-5, 999.84, (1.0, -2.0, 0.0))
    assert cv.env_from_values(_roundtrip(cv.env_to_cdr(e), cv.ENVIRONMENT), DT) == e
    m = deserialize_message(cv.env_to_cdr(e), Environment)
    assert (m.header.frame_id, m.pressure_pa, m.dynamic_viscosity_pas, m.wind_ned_mps[1]) == ("ned", 89876.1,
                                                                                              1.7579e-5, -2.0)
    c = AeroCoefficients(1.2, 0.01, -0.002, 0.01348, 0.131, 0.5, 0.2, -0.03, -1.1, 0.2, 0.0, 0.01, -0.02, 20.1,
                         -77.0, -20.1, 77.0, -1200.0, -1200.0, -190.0, True)
    a = AeroOutput(k * DT, k, (-300.0, 1.0, -2.0), (0.1, -20.0, 3.0), 410.0, 95000.0, c)
    assert cv.aero_from_values(_roundtrip(cv.aero_to_cdr(a), cv.AERO), DT) == a
    m = deserialize_message(cv.aero_to_cdr(a), AeroLoads)
    assert (m.mach, m.alpha_rad, m.reference_area_m2, m.reference_length_m, m.ca, m.clp, m.mach_clamped) == (
        1.2, 0.01, 0.01348, 0.131, 0.5, -190.0, True)
    assert (m.airspeed_mps, m.dynamic_pressure_pa, m.moment_body_frd_nm[1]) == (410.0, 95000.0, -20.0)
    r = RecoveryOutput(k * DT, k, (1.0, 2.0, 3.0), ParachuteLoad(k * DT, 0.3, 1.2, 0.35), True, False, 0.5, 0.0)
    assert cv.recovery_from_values(_roundtrip(cv.recovery_to_cdr(r), cv.RECOVERY), DT) == r
    m = deserialize_message(cv.recovery_to_cdr(r), RecoveryLoads)
    assert (m.drag_area_rate_m2ps, m.drogue_deployed, m.main_deployed, m.drogue_fill_fraction) == (1.2, True, False,
                                                                                                   0.5)


def test_elastic_event_and_ack_messages_read_by_rclpy():
    from rocket_aero.aeroelastic import ElasticOutput
    from rocket_core.types import FlightEvent as Event
    e = ElasticOutput(0.5, 50, "one_way", (12.5, 40.0), (1e-3, 2e-4), (0.1, 0.2), (-1e-3, 0.0), (0.0, 0.3),
                      (0.0, 0.004, -0.003), 0.01, 0.02, 0.03, 0.04, (0.0, 5.0, -6.0), (0.0, 7.0, 8.0))
    m = deserialize_message(cv.elastic_to_cdr(e), AeroelasticState)
    assert (m.coupling, list(m.frequencies_hz), list(m.modal_yaw_rate), m.delta_cn_yaw) == ("one_way", [12.5, 40.0],
                                                                                           [0.0, 0.3], 0.04)
    assert math.isclose(m.nose_tip_deflection_m, 0.005) and list(m.delta_moment_body_frd_nm) == [0.0, 7.0, 8.0]
    ev = deserialize_message(cv.event_to_cdr(Event("apogee", 25.5, 2550, 8854.7, "dynamics", (1.0,) * 13)),
                             FlightEvent)
    assert (ev.name, ev.source_node, ev.value, ev.step, len(ev.state)) == ("apogee", "dynamics", 8854.7, 2550, 13)
    assert (ev.header.stamp.sec, ev.header.stamp.nanosec) == (25, 500_000_000)
    a = deserialize_message(cv.ack_to_cdr(StepAck.READY, 0.0, "recorder"), StepAck)
    assert (a.step, a.participant) == (StepAck.READY, "recorder")


def test_stamp_is_nanosecond_exact():
    st = cv.stamp(299.84)
    assert (st.sec, st.nanosec) == (299, 840000000)
