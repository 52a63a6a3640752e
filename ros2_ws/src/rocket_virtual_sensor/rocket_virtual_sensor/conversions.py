"""Sensor samples -> standard messages (sensor_msgs, nav_msgs) in REP-103 / REP-145 form, as CDR bytes.

Each function returns the serialised message (rocket_core.ros.cdr), which the node publishes as is;
the flat values follow the message's fields in order (the codec's ``names``).
"""
from __future__ import annotations

import math

from geometry_msgs.msg import TwistWithCovarianceStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import FluidPressure, Imu, MagneticField, NavSatFix, NavSatStatus

from rocket_core.ros.cdr import codec, encode_tf_message
from rocket_core.ros.conversions import stamp_pair

IMU, GNSS, GNSS_VELOCITY, BARO, MAG, ODOMETRY = (codec(c) for c in (Imu, NavSatFix, TwistWithCovarianceStamped,
                                                                    FluidPressure, MagneticField, Odometry))
_NO_ORIENTATION = (0.0, 0.0, 0.0, 1.0, -1.0) + (0.0,) * 8    # identity, covariance[0] = -1: not reported
_ZERO36 = (0.0,) * 36


def _diagonal3(var: float) -> tuple:
    return (var, 0.0, 0.0, 0.0, var, 0.0, 0.0, 0.0, var)


def imu_to_cdr(s) -> bytes:
    return IMU.encode((*stamp_pair(s.t), s.frame_id, *_NO_ORIENTATION, *s.angular_velocity,
                       *_diagonal3(s.gyro_variance), *s.linear_acceleration, *_diagonal3(s.accel_variance)))


def gnss_to_cdr(g) -> bytes:
    ve, vn, vu = g.variance_enu
    kind = NavSatFix.COVARIANCE_TYPE_DIAGONAL_KNOWN if g.status == 0 else NavSatFix.COVARIANCE_TYPE_UNKNOWN
    return GNSS.encode((*stamp_pair(g.t_measured), g.frame_id, g.status, NavSatStatus.SERVICE_GPS, g.latitude_deg,
                        g.longitude_deg, g.altitude_m, ve, 0.0, 0.0, 0.0, vn, 0.0, 0.0, 0.0, vu, kind))


def gnss_velocity_to_cdr(g) -> bytes:
    """ENU velocity of the fix (the ublox_gps driver's fix_velocity convention); NaN without a fix."""
    var = g.velocity_variance
    ang = -1.0 if not math.isnan(var) else math.nan          # angular: not measured
    cov = [0.0] * 36
    cov[0] = cov[7] = cov[14] = var
    cov[21] = cov[28] = cov[35] = ang
    return GNSS_VELOCITY.encode((*stamp_pair(g.t_measured), g.frame_id, *g.velocity_enu, 0.0, 0.0, 0.0, *cov))


def baro_to_cdr(b) -> bytes:
    return BARO.encode((*stamp_pair(b.t), b.frame_id, b.pressure_pa, b.variance))


def mag_to_cdr(s) -> bytes:
    return MAG.encode((*stamp_pair(s.t), s.frame_id, *s.field_t, *_diagonal3(s.variance)))


def _odometry(o, pose_covariance, twist_covariance, angular) -> bytes:
    w, x, y, z = o.orientation_flu_enu
    return ODOMETRY.encode((*stamp_pair(o.t), "map", "base_link", *o.position_enu, x, y, z, w, *pose_covariance,
                            *o.velocity_flu, *angular, *twist_covariance))


def nav_to_cdr(o) -> bytes:
    """A navigation solution (NavOdometry) as nav_msgs/Odometry with its covariance and angular rate."""
    return _odometry(o, o.pose_covariance, o.twist_covariance, o.angular_velocity_flu)


def truth_to_cdr(o) -> bytes:
    """Ground truth (TruthOdometry) as nav_msgs/Odometry, covariances zero."""
    return _odometry(o, _ZERO36, _ZERO36, o.angular_velocity_flu)


def tf_to_cdr(ts) -> bytes:
    """A TransformSet (rocket_virtual_sensor.model) as tf2_msgs/TFMessage, every transform stamped ts.t."""
    sec, nsec = stamp_pair(ts.t)
    return encode_tf_message([(sec, nsec, f.parent, f.child, *f.translation, *f.rotation_xyzw)
                              for f in ts.transforms])


def step_messages(out):
    """The messages of one step's SensorOutputs, in the order the sensor node publishes them: (topic key of
    rocket_core.schedule.TOPICS, CDR bytes). The node and the dataset writer both use this."""
    for s in out.imu:
        yield "imu", imu_to_cdr(s)
    if out.gnss is not None:
        yield "gnss", gnss_to_cdr(out.gnss)
        yield "gnss_vel", gnss_velocity_to_cdr(out.gnss)
    if out.baro is not None:
        yield "baro", baro_to_cdr(out.baro)
    if out.mag is not None:
        yield "mag", mag_to_cdr(out.mag)
    if out.nav is not None:
        yield "nav", nav_to_cdr(out.nav)
        yield "dead_reckoning", nav_to_cdr(out.dead_reckoning)
    yield "ground_truth", truth_to_cdr(out.truth)
    yield "tf", tf_to_cdr(out.tf)
    if out.tf_static is not None:
        yield "tf_static", tf_to_cdr(out.tf_static)
