"""The input check where lockstep data enters a node (rocket_core.ros.guard): the models' own outputs of a
real flight pass, step for step; a message out of sequence, stamped off its step, or holding a NaN, an
infinity or an absurd magnitude is refused, naming the field."""
import math
from pathlib import Path

import pytest
from rclpy.serialization import serialize_message

from rocket_bringup.inprocess import serialised_inputs
from rocket_core.config import load_config
from rocket_core.config_tools import derived_config
from rocket_core.ros import conversions as cv
from rocket_core.ros.guard import LIMIT, InputCheck

DT = 0.01
MISSION = Path(__file__).parents[2] / "rocket_bringup" / "config" / "ad_astra_ii.yaml"


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    """The serialised per-step inputs of the first 3 s of the nominal flight, as the producers send them."""
    cfg = derived_config(MISSION, tmp_path_factory.mktemp("guard") / "g.yaml", {"mission.max_time_s": 3.0})
    return serialised_inputs(load_config(cfg))


def test_the_producers_outputs_pass_in_order(outputs):
    for key, msgs in outputs.items():
        check = InputCheck(key, DT)
        assert len(msgs) >= 300
        for k, data in enumerate(msgs):
            step, v, problem = check.take(data)
            assert (step, problem) == (k, None), (key, k, problem)


def test_out_of_sequence_steps_are_refused(outputs):
    msgs = outputs["aero_loads"]
    check = InputCheck("aero_loads", DT)
    for data in msgs[:5]:
        assert check.take(data)[2] is None
    assert "step 7 arrived where step 5 was due" in check.take(msgs[7])[2]        # ahead
    assert "step 3 arrived where step 5 was due" in check.take(msgs[3])[2]        # again
    assert check.take(msgs[5])[2] is None                                         # the step due still passes


def _mutated(data: bytes, key: str, field: str, value, index: int = 0) -> bytes:
    """The message with one field changed, serialised by rclpy (as anybody's node would send it)."""
    codec = cv.READERS[key][0]
    msg = codec.to_msg(codec.decode(data))
    if field == "stamp":
        msg.header.stamp.sec, msg.header.stamp.nanosec = value
    else:
        current = getattr(msg, field)
        if hasattr(current, "__len__"):
            current = list(current)
            current[index] = value
            value = current
        setattr(msg, field, value)
    return serialize_message(msg)


@pytest.mark.parametrize("key,field,value,index,says", [
    ("state", "position_ecef_m", math.nan, 0, "field 'position_ecef_m[0]' = nan"),
    ("state", "mass_kg", math.inf, 0, "field 'mass_kg' = inf"),
    ("environment", "density_kgpm3", -math.inf, 0, "field 'density_kgpm3' = -inf"),
    ("aero_loads", "force_body_frd_n", 1e300, 2, "field 'force_body_frd_n[2]' = 1e+300"),
    ("recovery_loads", "force_body_frd_n", -2 * LIMIT, 1, "field 'force_body_frd_n[1]' = -2000000000000.0"),
    ("aero_loads", "stamp", (-5, 0), 0, "stamp -5 s 0 ns is not the time of step 10"),
    ("state", "stamp", (0, 100_000_001), 0, "is not the time of step 10"),
])
def test_non_finite_absurd_or_misstamped_values_are_refused_naming_the_field(outputs, key, field, value, index, says):
    msgs = outputs[key]
    check = InputCheck(key, DT)
    for data in msgs[:10]:
        assert check.take(data)[2] is None
    step, _, problem = check.take(_mutated(msgs[10], key, field, value, index))
    assert step == 10 and says in problem
    assert check.take(msgs[10])[2] is None        # refused, not taken: the step is still due


def test_a_large_but_physical_value_passes(outputs):
    """The bound is a plausibility limit, not a model: 1e11 (N, m or Pa) is finite and below it."""
    check = InputCheck("aero_loads", DT)
    data = _mutated(outputs["aero_loads"][0], "aero_loads", "force_body_frd_n", 1e11, 0)
    assert check.take(data)[2] is None


def test_an_unreadable_message_is_refused():
    check = InputCheck("state", DT)
    assert "unreadable as rocket_msgs/msg/RocketState" in check.take(b"\x00\x01\x00\x00garbage")[2]
