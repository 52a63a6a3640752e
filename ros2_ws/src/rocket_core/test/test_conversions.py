"""Message conversions are exact for float64: model data -> message -> CDR -> message -> model data."""
from rclpy.serialization import deserialize_message, serialize_message
from rocket_msgs.msg import AeroLoads, Environment, RecoveryLoads, RocketState

from rocket_core.loadmodel import AeroCoefficients, ParachuteLoad
from rocket_core.ros import conversions as cv
from rocket_core.types import AeroOutput, EnvironmentSample, RecoveryOutput, VehicleState

DT = 0.01


def _roundtrip(msg, cls):
    return deserialize_message(serialize_message(msg), cls)


def test_state_round_trip_is_bit_exact():
    k = 1234
    s = VehicleState(k * DT, k, (1.0e6 / 3, -2.0 / 7, 5.1e6 + 0.1), (0.1, 1 / 3, -7.7), (0.5, 0.5, 0.5, 0.5),
                     (1e-5, 2.0 / 3, -0.3), -36.85, 143.75, 1234.5678, 1014.5678, (1.0, 2.0, -3.0),
                     (0.7, 0.1, 0.7, 0.1), (0.0, 0.0, 9.79), 33.52, 2.0965, (0.14, 14.2, 14.2), 4698.6,
                     (4698.6, 0.0, 0.0), (140.0, 0.01, -0.02), 2)
    assert cv.state_from_msg(_roundtrip(cv.state_to_msg(s), RocketState), DT) == s


def test_loads_and_environment_round_trip_is_bit_exact():
    k = 77
    e = EnvironmentSample(k * DT, k, 281.651, 89876.1, 1.1117, 336.43, 1.7579e-5, 999.84, (1.0, -2.0, 0.0))
    assert cv.env_from_msg(_roundtrip(cv.env_to_msg(e), Environment), DT) == e
    c = AeroCoefficients(1.2, 0.01, -0.002, 0.01348, 0.131, 0.5, 0.2, -0.03, -1.1, 0.2, 0.0, 0.01, -0.02, 20.1,
                         -77.0, -20.1, 77.0, -1200.0, -1200.0, -190.0, True)
    a = AeroOutput(k * DT, k, (-300.0, 1.0, -2.0), (0.1, -20.0, 3.0), 410.0, 95000.0, c)
    assert cv.aero_from_msg(_roundtrip(cv.aero_to_msg(a), AeroLoads), DT) == a
    r = RecoveryOutput(k * DT, k, (1.0, 2.0, 3.0), ParachuteLoad(k * DT, 0.3, 1.2, 0.35), True, False, 0.5, 0.0)
    assert cv.recovery_from_msg(_roundtrip(cv.recovery_to_msg(r), RecoveryLoads), DT) == r


def test_stamp_is_nanosecond_exact():
    st = cv.stamp(299.84)
    assert (st.sec, st.nanosec) == (299, 840000000)
