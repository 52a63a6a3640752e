"""The TF tree's message type and frames (the live tree is checked in test_graph's plain-subscriber test)."""
from __future__ import annotations

# ROS 2 Jazzy's tf2_msgs/msg/TFMessage hash, as Jazzy's generated C code carries it
# (tf2_msgs__msg__TFMessage__EXPECTED_HASH; the same 32 bytes in the generated code of two unrelated
# packages that reference the type): the workspace's tf2_msgs must give the same, or tf2, rviz and
# Foxglove on a full ROS 2 install would not take /tf from the twin
JAZZY_TF_MESSAGE_HASH = "RIHS01_e369d0f05a23ae52508854b66f6aa0437f3449d652e8cbf22d5abe85d020f087"
# and one of the types it references, to show the reference's generation matches the installed one
JAZZY_HEADER_HASH = "RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01"


def test_tf_message_type_hash_equals_jazzys():
    from rocket_bringup.mcap_io import type_hash
    assert type_hash("std_msgs/msg/Header") == JAZZY_HEADER_HASH
    assert type_hash("tf2_msgs/msg/TFMessage") == JAZZY_TF_MESSAGE_HASH


def test_an_imu_at_the_cg_is_a_static_frame(default_cfg):
    """With no IMU station (the IMU at the CG) every sensor frame is a static identity under base_link and
    /tf carries only the vehicle (and the EKF); with a station, the IMU's lever arm is on /tf."""
    from rocket_bringup.inprocess import Models
    from rocket_virtual_sensor.model import SensorModel
    m = Models(default_cfg)
    state = m.dynamics.observe(m.dynamics.initial_state())
    es, env = m.environment.step(m.environment.initial_state(), state)
    sensors = default_cfg.sensors.model_copy(update={"imu": default_cfg.sensors.imu.model_copy(
        update={"position_from_nose_m": None})})
    at_cg = SensorModel(sensors, default_cfg.mission.exchange_step_s, 1, default_cfg.launch, 7.292115e-5)
    out = at_cg.step(state, env)
    static = {(f.parent, f.child) for f in out.tf_static.transforms}
    assert static == {("map", "odom"), ("base_link", "imu_link"), ("base_link", "gnss_link"),
                      ("base_link", "baro_link"), ("base_link", "mag_link")}      # no EKF: no nav/odom
    assert [(f.parent, f.child) for f in out.tf.transforms] == [("odom", "base_link")]
    assert at_cg.step(state, env).tf_static is None                              # sent once
    out = m.sensor.step(state, env)
    lever = {(f.parent, f.child): f.translation for f in out.tf.transforms}[("base_link", "imu_link")]
    assert lever == (state.x_cg - 1.19, -0.0, -0.0) and lever[0] > 0.5      # ahead of the lift-off CG
