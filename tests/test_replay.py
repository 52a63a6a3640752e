"""Replay: a recorded file republished over DDS reaches a subscriber in another process, with its controls
(rate, window, loop, topic filters, remap), and bad recordings get a clear message."""
import os
import subprocess
import sys
import time

import pytest

from rocket_bringup.mcap_io import BagWriter

pytestmark = pytest.mark.graph

STEP_NS = 10_000_000
N = 200                          # 2 s of 10 ms steps


@pytest.fixture(scope="module")
def recording(tmp_path_factory):
    """An IMU topic (one message per 10 ms, its index in angular_velocity.x), /clock and a lockstep ack."""
    from rclpy.serialization import serialize_message
    from rocket_msgs.msg import StepAck
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import Imu
    from rocket_core.ros.qos import profile, qos_yaml
    w = BagWriter(tmp_path_factory.mktemp("rec"), "r", chunk_size=4096)
    w.add_topic("/imu/data", "sensor_msgs/msg/Imu", qos_yaml(profile("sensor")))
    w.add_topic("/clock", "rosgraph_msgs/msg/Clock", qos_yaml(profile("clock")))
    w.add_topic("/lockstep/sensor_ack", "rocket_msgs/msg/StepAck", qos_yaml(profile("lockstep")))
    for k in range(N):
        sec, nsec = divmod(k * STEP_NS, 1_000_000_000)
        c = Clock()
        c.clock.sec, c.clock.nanosec = sec, nsec
        w.write("/clock", serialize_message(c))
        m = Imu()
        m.header.stamp.sec, m.header.stamp.nanosec = sec, nsec
        m.angular_velocity.x = float(k)
        w.write("/imu/data", serialize_message(m))
        if k % 10 == 0:
            a = StepAck(step=k, participant="virtual_sensor")
            a.header.stamp.sec, a.header.stamp.nanosec = sec, nsec
            w.write("/lockstep/sensor_ack", serialize_message(a))
    w.close()
    return w.path


def replay_to_probe(path, args, topics, domain, expect=None, timeout=40):
    """Run `rocket-twin replay` in another process against a raw subscriber here; topic -> received bytes."""
    import rclpy
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from rocket_core.ros.participant import msg_class
    ctx = rclpy.context.Context()
    rclpy.init(context=ctx, domain_id=domain)
    got = {t: [] for t in topics}
    try:
        node = rclpy.create_node("replay_probe", context=ctx)
        for topic, type_name in topics.items():
            node.create_subscription(msg_class(type_name), topic, lambda b, t=topic: got[t].append(bytes(b)),
                                     QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE), raw=True)
        env = dict(os.environ, ROS_DOMAIN_ID=str(domain))
        proc = subprocess.Popen([sys.executable, "-m", "rocket_bringup.cli", "replay", str(path)] + args,
                                env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        ex = rclpy.executors.SingleThreadedExecutor(context=ctx)
        ex.add_node(node)
        t0 = time.monotonic()
        while proc.poll() is None and time.monotonic() - t0 < timeout:
            ex.spin_once(timeout_sec=0.02)
        t1 = time.monotonic()
        while time.monotonic() - t1 < 0.5:             # what is still on its way
            ex.spin_once(timeout_sec=0.02)
        out, err = proc.communicate(timeout=30)
    finally:
        rclpy.try_shutdown(context=ctx)
    return proc.returncode, out, err, got


def _recorded(path, topic):
    from mcap.reader import make_reader
    with open(path, "rb") as f:
        return [bytes(m.data) for _, c, m in make_reader(f).iter_messages(log_time_order=True) if c.topic == topic]


def _index(raw: bytes) -> float:
    from rclpy.serialization import deserialize_message
    from sensor_msgs.msg import Imu
    return deserialize_message(raw, Imu).angular_velocity.x


def test_replay_at_rate_0_and_10_gives_the_recorded_bytes_and_leaves_the_lockstep_out(recording):
    """Rate 0 (as fast as the reliable subscriber acknowledges) and rate 10: the subscriber gets every recorded
    message, payload bytes and order, on /imu/data and /clock (left out at rate 10 with --exclude); the graph's
    /lockstep/* topics are not replayed unless asked."""
    topics = {"/imu/data": "sensor_msgs/msg/Imu", "/clock": "rosgraph_msgs/msg/Clock",
              "/lockstep/sensor_ack": "rocket_msgs/msg/StepAck"}
    for args, domain in ((["--rate", "0"], 141), (["--rate", "10", "--exclude", "/clock"], 142)):
        code, out, err, got = replay_to_probe(recording, args, topics, domain)
        assert code == 0, err
        excluded = "--exclude" in args
        assert f"replayed {N if excluded else 2 * N} messages on {1 if excluded else 2} topics" in out
        assert got["/imu/data"] == _recorded(recording, "/imu/data"), args
        assert got["/clock"] == ([] if excluded else _recorded(recording, "/clock"))
        assert got["/lockstep/sensor_ack"] == []


def test_replay_window_loop_filter_and_remap(recording):
    """--start 1.0 --end 1.5 --loop 2 --topics /imu/data --remap /imu/data:=/imu/replayed: the steps
    1.00 .. 1.50 s twice, under the new name, nothing else."""
    topics = {"/imu/replayed": "sensor_msgs/msg/Imu", "/imu/data": "sensor_msgs/msg/Imu",
              "/clock": "rosgraph_msgs/msg/Clock"}
    code, out, err, got = replay_to_probe(recording, ["--rate", "0", "--start", "1.0", "--end", "1.5", "--loop", "2",
                                                      "--topics", "/imu/data", "--remap", "/imu/data:=/imu/replayed"],
                                          topics, 143)
    assert code == 0, err
    window = [float(k) for k in range(100, 151)]
    assert [_index(b) for b in got["/imu/replayed"]] == window + window
    assert got["/imu/data"] == [] and got["/clock"] == []


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "rocket_bringup.cli", "replay"] + [str(a) for a in args],
                          capture_output=True, text=True, timeout=60)


def test_bad_recordings_and_options_get_a_clear_message(recording, tmp_path):
    garbage = tmp_path / "garbage.mcap"
    garbage.write_bytes(os.urandom(4096))
    p = _cli(garbage)
    assert p.returncode == 2 and "not an MCAP file" in p.stderr and "Traceback" not in p.stderr
    from mcap.writer import Writer
    other = tmp_path / "other.mcap"
    with open(other, "wb") as f:
        w = Writer(f)
        w.start(profile="", library="someone else's logger")
        w.finish()
    p = _cli(other)
    assert p.returncode == 2 and "MCAP profile ''" in p.stderr and "accepted: the 'ros2' profile" in p.stderr
    for args, says in ((["--rate", "-1"], "--rate: -1.0: accepted a finite number >= 0"),
                       (["--remap", "imu"], "--remap 'imu': accepted FROM:=TO"),
                       (["--start", "2", "--end", "1"], "--end 1.0 is before --start 2.0")):
        p = _cli(recording, *args)
        assert p.returncode == 2 and says in p.stderr and "Traceback" not in p.stderr, (args, p.stderr)


def test_a_recording_cut_in_the_middle_replays_what_it_holds_and_says_so(recording, tmp_path):
    """A file cut at half its length (a killed writer): the complete records before the cut are replayed in
    order, the message says the file was cut, and the exit code is 1."""
    cut = tmp_path / "cut.mcap"
    raw = recording.read_bytes()
    cut.write_bytes(raw[:len(raw) // 2])
    code, out, err, got = replay_to_probe(cut, ["--rate", "0"], {"/imu/data": "sensor_msgs/msg/Imu"}, 144)
    assert code == 1 and "the file is cut short" in err and "Traceback" not in err
    idx = [_index(b) for b in got["/imu/data"]]
    assert 20 < len(idx) < N and idx == [float(k) for k in range(len(idx))]


def test_pause_step_and_resume_from_the_terminal(recording):
    """At rate 1, keys on a real terminal (a pty): space pauses (nothing more arrives), s publishes the next
    instant of the recording (its /clock and /imu/data of one log time), space resumes; in the end the
    subscriber has every recorded message, in order, as without the pause."""
    import pty

    import rclpy
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from rocket_core.ros.participant import msg_class
    topics = {"/imu/data": "sensor_msgs/msg/Imu", "/clock": "rosgraph_msgs/msg/Clock"}
    domain = 145
    ctx = rclpy.context.Context()
    rclpy.init(context=ctx, domain_id=domain)
    got = {t: [] for t in topics}
    master, slave = pty.openpty()
    proc = None
    try:
        node = rclpy.create_node("replay_probe", context=ctx)
        for topic, type_name in topics.items():
            node.create_subscription(msg_class(type_name), topic, lambda b, t=topic: got[t].append(bytes(b)),
                                     QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE), raw=True)
        ex = rclpy.executors.SingleThreadedExecutor(context=ctx)
        ex.add_node(node)
        proc = subprocess.Popen([sys.executable, "-m", "rocket_bringup.cli", "replay", str(recording), "--rate", "1"],
                                env=dict(os.environ, ROS_DOMAIN_ID=str(domain)), stdin=slave,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

        def spin(seconds):
            t0 = time.monotonic()
            while time.monotonic() - t0 < seconds:
                ex.spin_once(timeout_sec=0.01)
        t0 = time.monotonic()
        while len(got["/imu/data"]) < 30 and time.monotonic() - t0 < 40:
            ex.spin_once(timeout_sec=0.01)
        os.write(master, b" ")
        spin(0.5)
        paused = {t: len(v) for t, v in got.items()}
        spin(1.0)
        assert {t: len(v) for t, v in got.items()} == paused            # held: nothing published
        assert paused["/imu/data"] < N - 50
        os.write(master, b"s")
        spin(0.5)
        assert {t: len(v) for t, v in got.items()} == {t: n + 1 for t, n in paused.items()}   # one instant
        assert _index(got["/imu/data"][-1]) == float(paused["/imu/data"])
        os.write(master, b" ")
        while proc.poll() is None and time.monotonic() - t0 < 60:
            ex.spin_once(timeout_sec=0.01)
        spin(0.3)
        out, err = proc.communicate(timeout=30)
    finally:
        if proc is not None and proc.poll() is None:     # a failed assertion above: no replay left paused
            proc.kill()
        os.close(master)
        os.close(slave)
        rclpy.try_shutdown(context=ctx)
    assert proc.returncode == 0, err
    assert "paused at t = " in err and "playing from t = " in err
    assert got["/imu/data"] == _recorded(recording, "/imu/data") and got["/clock"] == _recorded(recording, "/clock")


def test_the_keys_pause_step_and_stop():
    """The controls' logic on its own: a step lets one instant through (every message of its log time), then
    holds again; q stops."""
    import threading

    from rocket_bringup.replay import Controls, Stop
    c = Controls(say=lambda text: None)
    assert c.gate(0) == 0.0
    c.key(" ")
    released = []

    def player():
        try:
            for t in (10, 20, 20, 30):
                c.gate(t)
                released.append(t)
        except Stop:
            released.append("stop")
    th = threading.Thread(target=player)
    th.start()
    time.sleep(0.3)
    assert released == []
    c.key("s")
    time.sleep(0.3)
    assert released == [10]
    c.key("s")
    time.sleep(0.3)
    assert released == [10, 20, 20]             # the instant at 20 holds two messages
    c.key("q")
    th.join(timeout=2)
    assert released == [10, 20, 20, "stop"]
