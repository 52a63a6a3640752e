"""Sensor samples -> standard messages (sensor_msgs, nav_msgs) in REP-103 / REP-145 form."""
from __future__ import annotations

import math

from geometry_msgs.msg import TwistWithCovarianceStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import FluidPressure, Imu, MagneticField, NavSatFix, NavSatStatus

from rocket_core.ros.conversions import stamp


def imu_to_msg(s) -> Imu:
    m = Imu()
    m.header.stamp = stamp(s.t)
    m.header.frame_id = s.frame_id
    m.orientation.w = 1.0
    m.orientation_covariance[0] = -1.0          # orientation not reported
    m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z = s.angular_velocity
    m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z = s.linear_acceleration
    for i in (0, 4, 8):
        m.angular_velocity_covariance[i] = s.gyro_variance
        m.linear_acceleration_covariance[i] = s.accel_variance
    return m


def gnss_to_msg(g) -> NavSatFix:
    m = NavSatFix()
    m.header.stamp = stamp(g.t)
    m.header.frame_id = g.frame_id
    m.status.status = g.status
    m.status.service = NavSatStatus.SERVICE_GPS
    m.latitude, m.longitude, m.altitude = g.latitude_deg, g.longitude_deg, g.altitude_m
    m.position_covariance[0], m.position_covariance[4], m.position_covariance[8] = g.variance_enu
    m.position_covariance_type = (NavSatFix.COVARIANCE_TYPE_DIAGONAL_KNOWN if g.status == 0
                                  else NavSatFix.COVARIANCE_TYPE_UNKNOWN)
    return m


def gnss_velocity_to_msg(g) -> TwistWithCovarianceStamped:
    """ENU velocity of the fix (the ublox_gps driver's fix_velocity convention); NaN without a fix."""
    m = TwistWithCovarianceStamped()
    m.header.stamp = stamp(g.t)
    m.header.frame_id = g.frame_id
    v = m.twist.twist.linear
    v.x, v.y, v.z = g.velocity_enu
    var = g.velocity_variance
    for i in (0, 7, 14):
        m.twist.covariance[i] = var
    for i in (21, 28, 35):
        m.twist.covariance[i] = -1.0 if not math.isnan(var) else math.nan   # angular: not measured
    return m


def baro_to_msg(b) -> FluidPressure:
    m = FluidPressure()
    m.header.stamp = stamp(b.t)
    m.header.frame_id = b.frame_id
    m.fluid_pressure = b.pressure_pa
    m.variance = b.variance
    return m


def mag_to_msg(s) -> MagneticField:
    m = MagneticField()
    m.header.stamp = stamp(s.t)
    m.header.frame_id = s.frame_id
    m.magnetic_field.x, m.magnetic_field.y, m.magnetic_field.z = s.field_t
    for i in (0, 4, 8):
        m.magnetic_field_covariance[i] = s.variance
    return m


def nav_to_msg(o) -> Odometry:
    """A navigation solution (NavOdometry) as nav_msgs/Odometry with its covariance."""
    m = truth_to_msg(o)
    m.pose.covariance = list(o.pose_covariance)
    m.twist.covariance = list(o.twist_covariance)
    return m


def truth_to_msg(o) -> Odometry:
    m = Odometry()
    m.header.stamp = stamp(o.t)
    m.header.frame_id = "map"
    m.child_frame_id = "base_link"
    p = m.pose.pose.position
    p.x, p.y, p.z = o.position_enu
    q = m.pose.pose.orientation
    q.w, q.x, q.y, q.z = o.orientation_flu_enu
    v = m.twist.twist.linear
    v.x, v.y, v.z = o.velocity_flu
    if hasattr(o, "angular_velocity_flu"):
        w = m.twist.twist.angular
        w.x, w.y, w.z = o.angular_velocity_flu
    return m
