"""Sensor samples on standard messages: REP-145 IMU, NavSatFix covariance, Odometry frames.

The node publishes the CDR bytes of rocket_virtual_sensor.conversions; each test reads them back
with rclpy's own deserialisation, as any subscriber does.
"""
import math

from geometry_msgs.msg import TwistWithCovarianceStamped
from nav_msgs.msg import Odometry
from rclpy.serialization import deserialize_message
from sensor_msgs.msg import FluidPressure, Imu, MagneticField, NavSatFix

from rocket_virtual_sensor import conversions as sc
from rocket_virtual_sensor.model import GnssFix, ImuSample, TruthOdometry


def imu_to_msg(s):
    return deserialize_message(sc.imu_to_cdr(s), Imu)


def gnss_to_msg(g):
    return deserialize_message(sc.gnss_to_cdr(g), NavSatFix)


def truth_to_msg(o):
    return deserialize_message(sc.truth_to_cdr(o), Odometry)


def test_imu_message_marks_orientation_unavailable_and_carries_variances():
    m = imu_to_msg(ImuSample(1.25, "imu_link", (0.1, -0.2, 0.3), (0.0, 0.0, 9.80665), 2.4e-7, 4.8e-5))
    assert m.header.frame_id == "imu_link" and (m.header.stamp.sec, m.header.stamp.nanosec) == (1, 250000000)
    assert m.orientation_covariance[0] == -1.0          # robot_localization: no orientation
    assert m.linear_acceleration.z == 9.80665
    assert list(m.angular_velocity_covariance[[0, 4, 8]]) == [2.4e-7] * 3
    assert list(m.linear_acceleration_covariance) == [4.8e-5, 0, 0, 0, 4.8e-5, 0, 0, 0, 4.8e-5]
    assert (m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w) == (0.0, 0.0, 0.0, 1.0)


def test_navsatfix_is_a_valid_diagonal_fix():
    m = gnss_to_msg(GnssFix(3.0, 2.95, "gnss_link", -36.85, 143.75, 1234.5, (2.25, 2.25, 9.0), 0))
    assert m.status.status >= 0                         # "a fix is valid when status >= STATUS_FIX"
    assert m.position_covariance_type == NavSatFix.COVARIANCE_TYPE_DIAGONAL_KNOWN
    assert (m.position_covariance[0], m.position_covariance[4], m.position_covariance[8]) == (2.25, 2.25, 9.0)
    assert not any(math.isnan(v) for v in (m.latitude, m.longitude, m.altitude))


def test_odometry_frames_follow_rep105():
    m = truth_to_msg(TruthOdometry(0.5, (1.0, 2.0, 3.0), (1.0, 0.0, 0.0, 0.0), (4.0, 0.0, 0.0), (0.0, 0.0, 0.1)))
    assert (m.header.stamp.sec, m.header.stamp.nanosec) == (0, 500_000_000)
    assert (m.header.frame_id, m.child_frame_id) == ("map", "base_link")
    assert (m.pose.pose.position.x, m.pose.pose.position.z) == (1.0, 3.0)
    assert m.twist.twist.angular.z == 0.1 and m.twist.twist.linear.x == 4.0
    # [w, x, y, z] in the sample, x y z w in geometry_msgs/Quaternion
    q = truth_to_msg(TruthOdometry(0.5, (0, 0, 0), (0.5, 0.5, -0.5, 0.5), (0, 0, 0), (0, 0, 0))).pose.pose.orientation
    assert (q.x, q.y, q.z, q.w) == (0.5, -0.5, 0.5, 0.5)


def test_no_fix_is_marked_and_carries_no_position():
    nan = math.nan
    m = gnss_to_msg(GnssFix(5.05, 5.0, "gnss_link", nan, nan, nan, (nan, nan, nan), -1))
    assert m.status.status == -1                         # STATUS_NO_FIX
    assert m.position_covariance_type == NavSatFix.COVARIANCE_TYPE_UNKNOWN
    assert (m.header.stamp.sec, m.header.stamp.nanosec) == (5, 0)          # the measurement time, not 5.05
    v = deserialize_message(sc.gnss_velocity_to_cdr(GnssFix(5.05, 5.0, "gnss_link", nan, nan, nan, (nan,) * 3, -1)),
                            TwistWithCovarianceStamped)
    assert all(math.isnan(x) for x in v.twist.covariance[[0, 7, 14, 21, 28, 35]])


def test_fix_velocity_is_enu_with_its_variance_and_no_angular_part():
    g = GnssFix(3.0, 2.95, "gnss_link", -36.85, 143.75, 1234.5, (2.25, 2.25, 9.0), 0, (1.0, 2.0, 300.0), 0.01)
    v = deserialize_message(sc.gnss_velocity_to_cdr(g), TwistWithCovarianceStamped)
    assert v.header.frame_id == "gnss_link"
    assert (v.twist.twist.linear.x, v.twist.twist.linear.y, v.twist.twist.linear.z) == (1.0, 2.0, 300.0)
    assert list(v.twist.covariance[[0, 7, 14]]) == [0.01] * 3 and list(v.twist.covariance[[21, 28, 35]]) == [-1.0] * 3
    assert sum(v.twist.covariance != 0) == 6


def test_local_frame_conversions():
    """ECEF <-> launch-site ENU and body FLU, in the one place the sensors and the filters share."""
    import numpy as np
    from rocket_core import frames
    from rocket_virtual_sensor.model import LocalFrame
    lat, lon = math.radians(-36.85), math.radians(143.75)
    lf = LocalFrame(lat, lon, 220.0)
    north = np.array(frames.geodetic_to_ecef(lat, lon, 220.0))
    c_en = np.array(frames.dcm_ned_to_ecef(lat, lon))
    assert lf.position_enu(north + c_en @ np.array([100.0, 0.0, 0.0])) == __import__("pytest").approx([0, 100, 0], abs=1e-6)
    assert lf.position_enu(north + c_en @ np.array([0.0, 0.0, -50.0])) == __import__("pytest").approx([0, 0, 50], abs=1e-6)
    # a body whose FLU axes are east, north, up is the identity orientation in ENU
    c_flu_ecef = c_en @ np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    q = lf.orientation_flu_enu(c_flu_ecef)
    assert abs(abs(q[0]) - 1.0) < 1e-12


def test_baro_mag_and_navigation_messages():
    from rocket_virtual_sensor.model import BaroSample, MagSample, NavOdometry
    b = deserialize_message(sc.baro_to_cdr(BaroSample(1.0, "baro_link", 101325.0, 1.44)), FluidPressure)
    assert (b.fluid_pressure, b.variance) == (101325.0, 1.44) and b.header.frame_id == "baro_link"
    m = deserialize_message(sc.mag_to_cdr(MagSample(1.0, "mag_link", (2e-5, 4e-6, -5.5e-5), 1e-13)), MagneticField)
    assert m.magnetic_field.z == -5.5e-5 and m.magnetic_field_covariance[4] == 1e-13
    cov = tuple(float(i == j) * (i + 1) for i in range(6) for j in range(6))
    o = deserialize_message(sc.nav_to_cdr(NavOdometry(2.0, "ekf", (1.0, 2.0, 3.0), (1.0, 0.0, 0.0, 0.0),
                                                      (5.0, 0.0, 0.0), cov, cov, (0.1, -0.2, 0.3))), Odometry)
    assert (o.header.frame_id, o.child_frame_id) == ("map", "base_link")
    assert o.pose.covariance[7] == 2.0 and o.twist.covariance[35] == 6.0
    w = o.twist.twist.angular
    assert (w.x, w.y, w.z) == (0.1, -0.2, 0.3)
