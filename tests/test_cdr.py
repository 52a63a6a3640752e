"""The CDR codec against two independent serialisers, for every message type the graph publishes or reads.

Random field values (hypothesis) -> the codec's bytes, which must
  * equal rclpy's ``serialize_message`` in every byte of the message but the alignment padding,
    which Fast CDR leaves uninitialised (seen as ``3a 64 64``) where the codec writes zeros.
    rclpy's buffer can be longer: rmw_serialize reports its size estimate, which for types with
    sequences exceeds the message (by 16 bytes for an AeroelasticState with its five sequences
    empty); what follows the message there is not part of it (the publisher puts the exact length
    on the wire);
  * equal bit for bit what rosbags (a CDR implementation independent of rclpy and of the codec)
    writes for the message it reads from rclpy's bytes (cut to the message, as rosbags insists on
    the exact size), zeros in the padding;
  * deserialise with rclpy's ordinary ``deserialize_message`` to the same field values;
and rclpy's bytes decode with the codec to the same values.
"""
from __future__ import annotations

import math
import struct
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from rclpy.serialization import deserialize_message, serialize_message
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from rocket_core.ros.cdr import BASIC_LEAF, SEQUENCE_LEAF, STRING_LEAF, Codec, CodecError, codec
from rocket_core.ros.participant import msg_class
from rocket_core.schedule import TOPICS

MSG_DIR = Path(__file__).resolve().parents[1] / "ros2_ws" / "src" / "rocket_msgs" / "msg"
TF_TYPE = "tf2_msgs/msg/TFMessage"      # a sequence of messages: rocket_core.ros.cdr.encode_tf_message
TYPES = sorted({t.type for t in TOPICS.values()} - {TF_TYPE})


@pytest.fixture(scope="module")
def typestore():
    ts = get_typestore(Stores.ROS2_JAZZY)
    for f in sorted(MSG_DIR.glob("*.msg")):
        ts.register(get_types_from_msg(f.read_text(), f"rocket_msgs/msg/{f.stem}"))
    return ts


_INT = {"B": (0, 2**8 - 1), "b": (-2**7, 2**7 - 1), "H": (0, 2**16 - 1), "h": (-2**15, 2**15 - 1),
        "I": (0, 2**32 - 1), "i": (-2**31, 2**31 - 1), "Q": (0, 2**64 - 1), "q": (-2**63, 2**63 - 1)}


def _scalar(fmt):
    if fmt == "?":
        return st.booleans()
    if fmt == "d":
        return st.floats(allow_nan=True, allow_infinity=True)
    if fmt == "f":
        return st.floats(width=32, allow_nan=False)
    return st.integers(*_INT[fmt])


def _values(c: Codec):
    parts = []
    for _, kind, fmt, n in c.leaves:
        if kind == BASIC_LEAF:
            parts += [_scalar(fmt)] * n
        elif kind == STRING_LEAF:
            parts.append(st.text(st.characters(blacklist_categories=("Cs",), blacklist_characters="\x00"),
                                 max_size=12))
        else:
            parts.append(st.lists(_scalar(fmt), max_size=7).map(tuple))
    return st.tuples(*parts)


def _same(a, b) -> bool:
    """Field values equal, NaN equal to NaN (bit for bit)."""
    if isinstance(a, tuple):
        return isinstance(b, tuple) and len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and math.isnan(a):
        return isinstance(b, float) and struct.pack("<d", a) == struct.pack("<d", b)
    return a == b and type(a) is type(b) or (isinstance(a, float) and a == b)


@pytest.mark.parametrize("type_name", TYPES)
def test_codec_bytes_equal_two_independent_serialisers(type_name, typestore):
    c = codec(msg_class(type_name))
    has_sequence = any(kind == SEQUENCE_LEAF for _, kind, _, _ in c.leaves)

    @settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(_values(c))
    def check(values):
        ours = c.encode(values)
        ref = serialize_message(c.to_msg(values))
        assert len(ref) >= len(ours) and (len(ref) == len(ours) or has_sequence)
        differ = [i for i in range(len(ours)) if ours[i] != ref[i]]
        assert all(ours[i] == 0 for i in differ), f"non-padding bytes differ at {differ}"
        msg = typestore.deserialize_cdr(ref[:len(ours)], type_name)
        assert ours == bytes(typestore.serialize_cdr(msg, type_name))
        assert _same(c.flatten(deserialize_message(ours, c.cls)), values)
        assert _same(c.decode(ref), values)
        assert _same(c.decode(ours), values)
    check()


def test_the_empty_message_of_each_type_round_trips():
    for type_name in TYPES:
        c = codec(msg_class(type_name))
        m = c.cls()
        assert _same(c.decode(serialize_message(m)), c.flatten(m))


def test_fields_index_the_flat_values():
    from rocket_msgs.msg import RocketState
    c = codec(RocketState)
    assert c.field["header"] == slice(0, 3) and c.field["step"] == 3
    assert c.field["position_ecef_m"] == slice(4, 7) and c.field["quaternion_body_to_ecef"] == slice(10, 14)
    assert c.names[c.field["phase"]] == "phase" and c.size == len(c.names)


def test_wrong_value_count_and_unsupported_types_name_what_is_wrong():
    from rosgraph_msgs.msg import Clock
    with pytest.raises(ValueError, match="1 values given, 2 expected .*clock.sec, clock.nanosec"):
        codec(Clock).encode((1,))
    from rosidl_parser.definition import UnboundedWString

    class WideText:                     # the shape rosidl gives a message class with a wstring field
        SLOT_TYPES = (UnboundedWString(),)

        @staticmethod
        def get_fields_and_field_types():
            return {"text": "wstring"}
    with pytest.raises(CodecError, match="text: wide strings are not supported"):
        Codec(WideText)


_TEXT = st.text(st.characters(blacklist_categories=("Cs",), blacklist_characters="\x00"), max_size=12)
_TRANSFORM = st.tuples(st.integers(-2**31, 2**31 - 1), st.integers(0, 2**32 - 1), _TEXT, _TEXT,
                       *[st.floats(allow_nan=True, allow_infinity=True)] * 7)


@settings(max_examples=80, deadline=None)
@given(st.lists(_TRANSFORM, max_size=5))
def test_tf_messages_equal_two_independent_serialisers(typestore, transforms):
    """The /tf and /tf_static bytes (a sequence of TransformStamped, written by encode_tf_message) against
    rclpy and rosbags, as above; rclpy deserialises them to the same transforms."""
    from rocket_core.ros.cdr import encode_tf_message
    from tf2_msgs.msg import TFMessage
    ours = encode_tf_message(transforms)
    msg = deserialize_message(ours, TFMessage)
    got = [(t.header.stamp.sec, t.header.stamp.nanosec, t.header.frame_id, t.child_frame_id,
            t.transform.translation.x, t.transform.translation.y, t.transform.translation.z,
            t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w)
           for t in msg.transforms]
    assert _same(tuple(map(tuple, got)), tuple(map(tuple, transforms)))
    ref = serialize_message(msg)
    assert len(ref) >= len(ours)
    differ = [i for i in range(len(ours)) if ours[i] != ref[i]]
    assert all(ours[i] == 0 for i in differ), f"non-padding bytes differ at {differ}"
    assert ours == bytes(typestore.serialize_cdr(typestore.deserialize_cdr(ref[:len(ours)], TF_TYPE), TF_TYPE))
