"""Sensor samples on standard messages: REP-145 IMU, NavSatFix covariance, Odometry frames."""
import math

from nav_msgs.msg import Odometry
from sensor_msgs.msg import NavSatFix

from rocket_virtual_sensor.conversions import gnss_to_msg, imu_to_msg, truth_to_msg
from rocket_virtual_sensor.model import GnssFix, ImuSample, TruthOdometry


def test_imu_message_marks_orientation_unavailable_and_carries_variances():
    m = imu_to_msg(ImuSample(1.25, "imu_link", (0.1, -0.2, 0.3), (0.0, 0.0, 9.80665), 2.4e-7, 4.8e-5))
    assert m.header.frame_id == "imu_link" and (m.header.stamp.sec, m.header.stamp.nanosec) == (1, 250000000)
    assert m.orientation_covariance[0] == -1.0          # robot_localization: no orientation
    assert m.linear_acceleration.z == 9.80665
    assert list(m.angular_velocity_covariance[[0, 4, 8]]) == [2.4e-7] * 3


def test_navsatfix_is_a_valid_diagonal_fix():
    m = gnss_to_msg(GnssFix(3.0, "gnss_link", -36.85, 143.75, 1234.5, (2.25, 2.25, 9.0), 0))
    assert m.status.status >= 0                         # "a fix is valid when status >= STATUS_FIX"
    assert m.position_covariance_type == NavSatFix.COVARIANCE_TYPE_DIAGONAL_KNOWN
    assert (m.position_covariance[0], m.position_covariance[4], m.position_covariance[8]) == (2.25, 2.25, 9.0)
    assert not any(math.isnan(v) for v in (m.latitude, m.longitude, m.altitude))


def test_odometry_frames_follow_rep105():
    m = truth_to_msg(TruthOdometry(0.5, (1.0, 2.0, 3.0), (1.0, 0.0, 0.0, 0.0), (4.0, 0.0, 0.0), (0.0, 0.0, 0.1)))
    assert isinstance(m, Odometry)
    assert (m.header.frame_id, m.child_frame_id) == ("map", "base_link")
    assert (m.pose.pose.position.x, m.pose.pose.position.z) == (1.0, 3.0)
