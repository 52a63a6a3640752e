"""The MCAP writer against rosbag2's conventions and the independent rosbags reader; crash recovery."""
from pathlib import Path

from rosbags.highlevel import AnyReader

from rocket_bringup.mcap_io import BagWriter, full_text, is_complete, recover, stamp_ns


def _imu_bytes(t_ns):
    from rclpy.serialization import serialize_message
    from sensor_msgs.msg import Imu
    m = Imu()
    m.header.stamp.sec, m.header.stamp.nanosec = divmod(t_ns, 1_000_000_000)
    m.linear_acceleration.z = 9.80665
    return serialize_message(m)


def test_full_text_of_imu_lists_dependencies_alphabetically():
    text = full_text("sensor_msgs/msg/Imu")
    order = [line[5:] for line in text.splitlines() if line.startswith("MSG: ")]
    # rosbag2 LocalMessageDefinitionSource: depth first, each once, alphabetical per file
    assert order == ["geometry_msgs/Quaternion", "geometry_msgs/Vector3", "std_msgs/Header", "builtin_interfaces/Time"]
    assert text.count("=" * 80) == 4


def test_writer_output_reads_back_with_rosbags_and_log_time_is_the_stamp(tmp_path):
    w = BagWriter(tmp_path, "t")
    from rocket_core.ros.qos import profile, qos_yaml
    w.add_topic("/imu/data", "sensor_msgs/msg/Imu", qos_yaml(profile("sensor")))
    for k in range(50):
        w.write("/imu/data", _imu_bytes(k * 10_000_000))
    w.close()
    assert is_complete(w.path) and (tmp_path / "metadata.yaml").is_file()
    with AnyReader([w.path]) as r:
        rows = [(ts, r.deserialize(raw, c.msgtype)) for c, ts, raw in r.messages()]
        from rocket_core.schedule import QOS
        assert r.connections[0].ext.offered_qos_profiles[0].depth == QOS["sensor"][2]   # the offered QoS survives
    assert len(rows) == 50
    assert rows[7][0] == 70_000_000 and rows[7][1].linear_acceleration.z == 9.80665
    assert stamp_ns(_imu_bytes(1_234_000_000)) == 1_234_000_000


def test_truncated_file_is_recovered_up_to_the_damage(tmp_path):
    w = BagWriter(tmp_path, "t", chunk_size=4096)
    from rocket_core.ros.qos import profile, qos_yaml
    w.add_topic("/imu/data", "sensor_msgs/msg/Imu", qos_yaml(profile("sensor")))
    for k in range(2000):
        w.write("/imu/data", _imu_bytes(k * 10_000_000))
    w._f.flush()
    # the writer is killed: no summary, no footer, the tail of the last chunk cut
    data = Path(w.path).read_bytes()
    Path(w.path).write_bytes(data[: len(data) - 100])
    assert not is_complete(w.path)
    assert not (tmp_path / "metadata.yaml").exists()
    kept = recover(w.path, custom_data={"ros_domain_id": "17"})
    assert is_complete(w.path)
    with AnyReader([w.path]) as r:
        n = sum(1 for _ in r.messages())
    assert n == kept and 1500 < kept < 2000
    # like a closed recording: the rosbag2 metadata record in the file and metadata.yaml beside it, so the
    # folder opens as a rosbag2 bag (rosbags reads metadata.yaml) with the counts of what was kept
    import yaml
    from mcap.reader import make_reader
    with open(w.path, "rb") as f:
        rec = [m for m in make_reader(f).iter_metadata() if m.name == "rosbag2"]
    assert len(rec) == 1
    info = yaml.safe_load(rec[0].metadata["serialized_metadata"])["rosbag2_bagfile_information"]
    assert info["message_count"] == kept and info["custom_data"] == {"ros_domain_id": "17"}
    assert info["topics_with_message_count"][0]["topic_metadata"]["type"] == "sensor_msgs/msg/Imu"
    assert yaml.safe_load((tmp_path / "metadata.yaml").read_text())["rosbag2_bagfile_information"] == info
    with AnyReader([tmp_path]) as r:
        assert sum(c.msgcount for c in r.connections) == kept
        assert [c.topic for c in r.connections] == ["/imu/data"]


def test_a_negative_or_unreadable_stamp_is_counted_not_recorded_and_the_file_stays_whole(tmp_path):
    """What a foreign sender may put on a recorded topic (a stamp of -1 s, a message too short to hold a
    stamp) is refused by the writer, counted, and the file closes and reads as usual."""
    from rocket_core.ros.qos import profile, qos_yaml
    w = BagWriter(tmp_path, "t")
    w.add_topic("/imu/data", "sensor_msgs/msg/Imu", qos_yaml(profile("sensor")))
    assert w.write("/imu/data", _imu_bytes(10_000_000))
    assert not w.write("/imu/data", _imu_bytes(-1_000_000_000))
    assert not w.write("/imu/data", b"\x00\x01")
    assert not w.write("/imu/data", _imu_bytes(0), log_ns=-5)
    assert w.write("/imu/data", _imu_bytes(20_000_000))
    w.close()
    assert w.rejected == {"/imu/data": 3} and w.counts == {"/imu/data": 2}
    with AnyReader([w.path]) as r:
        assert [t for _, t, _ in r.messages()] == [10_000_000, 20_000_000]
