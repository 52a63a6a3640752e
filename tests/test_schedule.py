"""The stage table (rocket_core.schedule.STAGES) is the one statement of the wiring: the in-process
runner executes it, every node's subscriptions and publications come from it, the launch file starts its
participants; and the review items of issue 10 that are behaviour."""
import math
import subprocess
import sys
import types
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from rocket_core import schedule
from rocket_core.schedule import PARTICIPANTS, STAGES, TOPICS, inputs_of, outputs_of

ROOT = Path(__file__).resolve().parents[1]
CONTROL_SUBS = {"/lockstep/status"}            # every participant but dynamics listens for the end of the run
ROS_OWN = {"/rosout", "/parameter_events"}     # rclpy's own endpoints of every node


def test_topic_producers_and_consumers_are_derived_from_the_stages():
    for key, topic in TOPICS.items():
        if key in schedule.CONTROL:
            continue
        assert set(topic.producers) == {s.participant for s in STAGES if key in s.outputs}, key
        assert set(topic.consumers) == {s.participant for s in STAGES if key in s.inputs} - {"recorder"}, key
    assert schedule.DYNAMICS_WAITS == next(s.inputs for s in STAGES if s.name == "advance")
    assert {s.participant for s in STAGES} == set(PARTICIPANTS)


def test_in_process_runner_executes_the_stage_table(default_cfg, monkeypatch):
    """A stage that reads a topic the table does not give it stops the in-process run, naming both."""
    from rocket_bringup import inprocess
    short = default_cfg.model_copy(update={"mission": default_cfg.mission.model_copy(update={"max_time_s": 0.05})})
    order = []
    real = inprocess._Flight

    class Spy(real):
        def __getattribute__(self, name):
            if name in {s.name for s in STAGES} | {"sensors_"}:
                order.append(name)
            return object.__getattribute__(self, name)
    monkeypatch.setattr(inprocess, "_Flight", Spy)
    inprocess.run_inprocess(short, sensors=False)
    assert order[:len(STAGES)] == [inprocess.STAGE_METHODS.get(s.name, s.name) for s in STAGES]
    broken = tuple(replace(s, inputs=("state",)) if s.name == "aero" else s for s in STAGES)
    monkeypatch.setattr(inprocess, "STAGES", broken)
    with pytest.raises(KeyError, match="stage 'aero' reads 'environment'"):
        inprocess.run_inprocess(short, sensors=False)


@pytest.fixture(scope="module")
def nodes(default_config_path, tmp_path_factory):
    """Every node of the graph built in this process (real rclpy nodes, nothing spun)."""
    import rclpy
    from rocket_aero.aero_node import AeroNode
    from rocket_bringup.recorder_node import RecorderNode
    from rocket_dynamics.dynamics_node import DynamicsNode
    from rocket_env.environment_node import EnvironmentNode
    from rocket_recovery.recovery_node import RecoveryNode
    from rocket_virtual_sensor.sensor_node import SensorNode
    run_dir = tmp_path_factory.mktemp("wiring")
    # a domain of its own (no run uses 194), so that a graph test beside it on another worker never meets these names
    rclpy.init(args=["--ros-args", "-p", f"config_file:={default_config_path}", "-p", f"run_dir:={run_dir}"],
               domain_id=194)
    built = {}
    try:
        for name, cls in (("dynamics", DynamicsNode), ("environment", EnvironmentNode), ("aero", AeroNode),
                          ("recovery", RecoveryNode), ("virtual_sensor", SensorNode), ("recorder", RecorderNode)):
            built[name] = cls()
        yield built
    finally:
        for n in built.values():
            n.destroy_node()
        rclpy.shutdown()


@pytest.mark.parametrize("participant", PARTICIPANTS)
def test_each_node_subscribes_and_publishes_what_the_table_says(nodes, participant):
    node = nodes[participant]
    subs = {s.topic_name for s in node.subscriptions} - ROS_OWN
    pubs = {p.topic_name for p in node.publishers} - ROS_OWN
    want_subs = {TOPICS[k].name for k in inputs_of(participant)}
    want_pubs = {TOPICS[k].name for k in outputs_of(participant)}
    if participant == "dynamics":
        want_subs |= {TOPICS["ready"].name}
        want_pubs |= {TOPICS["status"].name}
    elif participant == "recorder":
        want_subs = {t.name for t in TOPICS.values()}                     # it records every topic
        want_pubs |= {TOPICS["ready"].name}
    else:
        want_subs |= CONTROL_SUBS
        want_pubs |= {TOPICS["ready"].name}
    assert subs == want_subs
    assert pubs == want_pubs


def test_launch_file_starts_the_participants_of_the_table(monkeypatch):
    """The launch file run against stand-ins for launch / launch_ros (not on PyPI): its node list."""
    made = []
    launch = types.ModuleType("launch")
    launch.LaunchDescription = lambda actions: actions
    actions = types.ModuleType("launch.actions")
    actions.DeclareLaunchArgument = lambda *a, **k: ("arg", a, k)
    subs = types.ModuleType("launch.substitutions")
    subs.LaunchConfiguration = lambda name: f"$({name})"
    lr = types.ModuleType("launch_ros")
    lr_actions = types.ModuleType("launch_ros.actions")

    def node(**kw):
        made.append((kw["package"], kw["executable"], kw["name"]))
        return kw
    lr_actions.Node = node
    aip = types.ModuleType("ament_index_python.packages")
    aip.get_package_share_directory = lambda pkg: "/share/" + pkg
    for name, mod in (("launch", launch), ("launch.actions", actions), ("launch.substitutions", subs),
                      ("launch_ros", lr), ("launch_ros.actions", lr_actions), ("ament_index_python.packages", aip)):
        monkeypatch.setitem(sys.modules, name, mod)
    ns = {}
    src = ROOT / "ros2_ws" / "src" / "rocket_bringup" / "launch" / "twin.launch.py"
    exec(compile(src.read_text(), str(src), "exec"), ns)
    ns["generate_launch_description"]()
    assert made == [schedule.EXECUTABLES[p] + (p,) for p in PARTICIPANTS]


def test_the_batch_flight_loop_flies_the_stages_of_the_table_in_order():
    """The compiled batch loop is one fused function: its stage sequence (marked '# stage NAME') must be
    the table's, less the stages that do not act on the flight."""
    import inspect
    import re
    from rocket_bringup.batch import flight
    table = tuple(s.name for s in STAGES if s.name not in flight.STAGES_LEFT_OUT)
    assert flight.STAGES_FLOWN == table
    assert set(flight.STAGES_LEFT_OUT) == {s.name for s in STAGES} - set(table)
    marked = tuple(re.findall(r"# stage (\w+)", inspect.getsource(flight.fly)))
    assert marked == table


# ---------------------------------------------------------------------------------------- review items
SOUNDING = """   PRES   HGHT   TEMP   DRCT   SKNT
    hPa      m      C    deg   knot
-----------------------------------
  990.0    220   15.0    270     10
  900.0   1030    9.0    280     20
  700.0   3010   -3.0    300     40
"""


def test_a_set_run_of_a_mission_with_a_sounding_file_finds_the_file(tmp_path, default_config_path):
    import yaml
    from rocket_core.config import load_config
    from rocket_core.config_tools import derived_config
    mission = tmp_path / "mission"
    mission.mkdir()
    (mission / "sonde.txt").write_text(SOUNDING)
    d = yaml.safe_load(default_config_path.read_text())
    src = default_config_path.parent
    d["vehicle"]["motor"]["eng_file"] = str(src / d["vehicle"]["motor"]["eng_file"])
    d["vehicle"]["motor"]["rse_file"] = str(src / d["vehicle"]["motor"]["rse_file"])
    d["environment"]["sounding_file"] = "sonde.txt"                  # relative to the mission file
    d["environment"]["wind"] = {"model": "sounding"}
    (mission / "m.yaml").write_text(yaml.safe_dump(d))
    out = derived_config(mission / "m.yaml", tmp_path / "elsewhere" / "m.yaml", {"mission.name": "with_set"})
    cfg = load_config(out)                                           # found from the derived copy's folder
    assert cfg.mission.name == "with_set" and Path(cfg.environment.sounding_file).is_absolute()
    from rocket_env.model import EnvironmentModel
    env = EnvironmentModel.from_config(cfg)
    n, e, _ = env.wind.at(0.0)                                       # 10 kt from 270 deg: air moves east
    assert e == pytest.approx(10 * 0.514444, rel=1e-6) and abs(n) < 1e-9
    p = subprocess.run([sys.executable, "-m", "rocket_bringup.cli", "validate", "--config", str(mission / "m.yaml"),
                        "--set", "mission.name=with_set"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr


def test_navigator_uses_the_configured_earth_rate():
    """At rest with earth.rotation false, strapdown with the true (zero) rate stays put; the WGS-84 rate
    the navigator used to hard-code would let it drift by Coriolis and centrifugal terms."""
    from rocket_core import frames
    from rocket_core.earth import Wgs84Earth
    from rocket_virtual_sensor.strapdown import Strapdown
    lat, lon = math.radians(-36.85), math.radians(143.75)
    p0 = np.array(frames.geodetic_to_ecef(lat, lon, 220.0))
    c = np.array(frames.dcm_ned_to_ecef(lat, lon))
    drift = {}
    for omega in (0.0, 7.292115e-5):
        earth = Wgs84Earth(omega=0.0)
        sd = Strapdown(earth if omega == 0.0 else Wgs84Earth(omega=omega), p0, (0.0, 0.0, 0.0), c)
        f_b = c.T @ -np.array(earth.gravitation(tuple(p0)))       # an accelerometer at rest, no rotation
        for _ in range(6000):
            sd.propagate(f_b, np.zeros(3), 0.01)
        drift[omega] = float(np.linalg.norm(sd.p - p0))
    assert drift[0.0] < 1e-6
    assert drift[7.292115e-5] > 1.0
