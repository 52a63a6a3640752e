"""CDR codec: ROS 2 messages straight to and from serialised bytes, as flat tuples.

rclpy's ``Publisher.publish`` accepts serialised ``bytes`` and a subscription created with
``raw=True`` hands its callback ``bytes``; with this codec a node never builds a message
object on its hot path (the constructor, the field setters' checks and rclpy's C conversion
were most of the graph's per-step CPU). The bytes are those rclpy's own serialisation gives
(``rclpy.serialization.serialize_message``), checked bit for bit for every type the graph
publishes or reads (tests/test_cdr.py), so every other reader on the wire sees ordinary messages.

Wire format: the 4-byte encapsulation header ``00 01 00 00`` (CDR, little endian), then the
fields depth first, each primitive aligned to its size (at most 8) counted from the end of the
header (XCDR1, as Fast DDS writes for ROS 2); strings as uint32 length (NUL included), bytes,
NUL; sequences as uint32 count then the elements (padded to their alignment only when there are
any, as Fast CDR writes them); fixed arrays as their elements.

Flat values: the leaves of the message in field order, depth first. A primitive is one value, a
fixed array of n primitives is n values, a string is one ``str``, a sequence of primitives is one
tuple. ``Codec.field`` maps each top-level field name to its index (or slice for a field of
several values) in that tuple.
"""
from __future__ import annotations

import importlib
import struct
from functools import lru_cache

from rosidl_parser.definition import (AbstractNestedType, AbstractSequence, AbstractString, AbstractWString, Array,
                                      BasicType, NamespacedType)

ENCAPSULATION = b"\x00\x01\x00\x00"       # CDR_LE, options 0
_HEADER_FMT = "<xBxx"                     # the header as a struct prefix (its one non-zero byte is packed as 1)
# rosidl basic type -> struct format character (the size is the alignment)
BASIC = {"boolean": "?", "octet": "B", "uint8": "B", "int8": "b", "uint16": "H", "int16": "h", "uint32": "I",
         "int32": "i", "uint64": "Q", "int64": "q", "float": "f", "double": "d"}
_U32 = struct.Struct("<I")

BASIC_LEAF, STRING_LEAF, SEQUENCE_LEAF = "basic", "string", "sequence"


class CodecError(TypeError):
    """A message type the codec does not encode (wide strings, sequences of messages, char)."""


def message_class(t: NamespacedType):
    return getattr(importlib.import_module(".".join(t.namespaces)), t.name)


def _basic(t, where: str) -> str:
    if not isinstance(t, BasicType) or t.typename not in BASIC:
        raise CodecError(f"{where}: type {getattr(t, 'typename', type(t).__name__)} is not supported by the CDR "
                         f"codec (supported: {', '.join(BASIC)}, strings, fixed arrays, sequences of those, "
                         f"nested messages)")
    return BASIC[t.typename]


def _leaves(cls, prefix: str = ""):
    """(path, kind, format character, count) of every leaf of a message class, depth first."""
    out = []
    for name, t in zip(cls.get_fields_and_field_types(), cls.SLOT_TYPES):
        path = prefix + name
        if isinstance(t, NamespacedType):
            out += _leaves(message_class(t), path + ".")
        elif isinstance(t, AbstractWString):
            raise CodecError(f"{path}: wide strings are not supported by the CDR codec")
        elif isinstance(t, AbstractString):
            out.append((path, STRING_LEAF, None, 1))
        elif isinstance(t, Array):
            v = t.value_type
            if isinstance(v, NamespacedType):
                for i in range(t.size):
                    out += _leaves(message_class(v), f"{path}[{i}].")
            elif isinstance(v, AbstractString):
                out += [(f"{path}[{i}]", STRING_LEAF, None, 1) for i in range(t.size)]
            else:
                out.append((path, BASIC_LEAF, _basic(v, path), t.size))
        elif isinstance(t, AbstractSequence):
            out.append((path, SEQUENCE_LEAF, _basic(t.value_type, path), None))
        elif isinstance(t, AbstractNestedType):  # pragma: no cover - every nested type is handled above
            raise CodecError(f"{path}: {type(t).__name__} is not supported by the CDR codec")
        else:
            out.append((path, BASIC_LEAF, _basic(t, path), 1))
    return out


def _pad(offset: int, size: int) -> int:
    """Bytes of padding before a primitive of ``size`` bytes at ``offset`` (from the header's end)."""
    return -offset % size


def _primitives(fmt: str, n: int, offset: int) -> tuple:
    """(struct format, offset after) of n primitives of format ``fmt`` at ``offset``, padding first."""
    size = struct.calcsize(fmt)
    p = _pad(offset, size)
    return "x" * p + (f"{n}{fmt}" if n > 1 else fmt), offset + p + size * n


class Codec:
    """Encoder and decoder of one message type (see the module docstring for the flat values)."""

    def __init__(self, cls):
        self.cls = cls
        self.leaves = tuple(_leaves(cls))
        self.names = []           # the flat value names, e.g. 'header.stamp.sec', 'position_ecef_m[2]'
        self.field = {}           # top-level field -> index (a field of one value) or slice of the flat values
        var = []                  # positions (in the flat values) and kinds of the variable-length leaves
        for path, kind, fmt, n in self.leaves:
            top = path.split(".")[0].split("[")[0]
            i = len(self.names)
            if kind == BASIC_LEAF and n > 1:
                self.names += [f"{path}[{k}]" for k in range(n)]
            else:
                self.names.append(path)
                if kind != BASIC_LEAF:
                    var.append((i, kind))
            start = self.field.get(top, i)
            start = start.start if isinstance(start, slice) else start
            self.field[top] = i if path == top and len(self.names) == i + 1 else slice(start, len(self.names))
        self.size = len(self.names)
        self._var = tuple(var)
        self._enc = {}
        # decoding: runs of fixed leaves between variable ones; a run's padding depends on where it
        # starts modulo 8, so each run keeps one Struct per start offset (built when first needed)
        self._ops = []
        run = []
        for _, kind, fmt, n in self.leaves:
            if kind == BASIC_LEAF:
                run.append((fmt, n))
                continue
            if run:
                self._ops.append([BASIC_LEAF, tuple(run), {}])
                run = []
            self._ops.append([kind, fmt, None])
        if run:
            self._ops.append([BASIC_LEAF, tuple(run), {}])

    def __repr__(self):
        return f"Codec({self.cls.__module__}.{self.cls.__name__}, {self.size} values)"

    # ------------------------------------------------------------------ encoding
    def _encoder(self, lengths: tuple) -> struct.Struct:
        """The Struct of the whole message for these string byte lengths and sequence counts."""
        fmt, off, li = [], 0, iter(lengths)
        for _, kind, f, n in self.leaves:
            if kind == BASIC_LEAF:
                piece, off = _primitives(f, n, off)
                fmt.append(piece)
            else:
                piece, off = _primitives("I", 1, off)
                fmt.append(piece)
                m = next(li)
                if kind == STRING_LEAF:
                    fmt.append(f"{m + 1}s")     # NUL-terminated: 's' pads the bytes with zeros
                    off += m + 1
                elif m:                       # no padding when empty (as Fast CDR writes it)
                    piece, off = _primitives(f, m, off)
                    fmt.append(piece)
        st = struct.Struct(_HEADER_FMT + "".join(fmt))
        self._enc[lengths] = st
        return st

    def encode(self, values) -> bytes:
        """Serialised message (encapsulation header included) of its flat values."""
        if len(values) != self.size:
            raise ValueError(f"{self!r}: {len(values)} values given, {self.size} expected ({', '.join(self.names)})")
        args = [1, *values]
        lengths = []
        for i, kind in reversed(self._var):
            v = args[i + 1]
            if kind == STRING_LEAF:
                b = v.encode()
                args[i + 1:i + 2] = (len(b) + 1, b)
                lengths.append(len(b))
            else:
                args[i + 1:i + 2] = (len(v), *v)
                lengths.append(len(v))
        lengths = tuple(reversed(lengths))
        st = self._enc.get(lengths) or self._encoder(lengths)
        return st.pack(*args)

    # ------------------------------------------------------------------ decoding
    @staticmethod
    def _run_struct(run, structs, start: int) -> struct.Struct:
        fmt, off = [], start
        for f, n in run:
            piece, off = _primitives(f, n, off)
            fmt.append(piece)
        st = structs[start] = struct.Struct("<" + "".join(fmt))
        return st

    def decode(self, data) -> tuple:
        """Flat values of a serialised message (bytes with the encapsulation header)."""
        if data[:2] != ENCAPSULATION[:2]:
            raise ValueError(f"{self!r}: not little-endian CDR (encapsulation {bytes(data[:4]).hex()})")
        out = []
        off = 0                      # from the end of the 4-byte header
        for kind, arg, structs in self._ops:
            if kind == BASIC_LEAF:
                st = structs.get(off & 7) or self._run_struct(arg, structs, off & 7)
                out += st.unpack_from(data, 4 + off)
                off += st.size
                continue
            off += _pad(off, 4)
            (n,) = _U32.unpack_from(data, 4 + off)
            off += 4
            if kind == STRING_LEAF:
                out.append(bytes(data[4 + off:3 + off + n]).decode())
                off += n
            elif n:
                size = struct.calcsize(arg)
                off += _pad(off, size)
                out.append(struct.unpack_from(f"<{n}{arg}", data, 4 + off))
                off += n * size
            else:
                out.append(())
        return tuple(out)

    # ------------------------------------------------------------------ message objects
    def flatten(self, msg) -> tuple:
        """Flat values of a message object."""
        out = []
        for path, kind, _, n in self.leaves:
            v = _get(msg, path)
            if kind == BASIC_LEAF and n > 1:
                out += [x.item() if hasattr(x, "item") else x for x in v]
            elif kind == SEQUENCE_LEAF:
                out.append(tuple(x.item() if hasattr(x, "item") else x for x in v))
            else:
                out.append(v)
        return tuple(out)

    def to_msg(self, values):
        """A message object of flat values."""
        msg = self.cls()
        i = 0
        for path, kind, _, n in self.leaves:
            if kind == BASIC_LEAF and n > 1:
                _set(msg, path, list(values[i:i + n]))
                i += n
            else:
                _set(msg, path, list(values[i]) if kind == SEQUENCE_LEAF else values[i])
                i += 1
        return msg


def _steps(path: str):
    for part in path.split("."):
        if "[" in part:
            name, idx = part[:-1].split("[")
            yield name, int(idx)
        else:
            yield part, None


def _get(msg, path: str):
    for name, idx in _steps(path):
        msg = getattr(msg, name)
        if idx is not None:
            msg = msg[idx]
    return msg


def _set(msg, path: str, value):
    steps = list(_steps(path))
    for name, idx in steps[:-1]:
        msg = getattr(msg, name)
        if idx is not None:
            msg = msg[idx]
    name, idx = steps[-1]
    if idx is None:
        setattr(msg, name, value)
    else:
        getattr(msg, name)[idx] = value


@lru_cache(maxsize=None)
def codec(cls) -> Codec:
    """The (shared) codec of a message class."""
    return Codec(cls)


_TIME = struct.Struct("<iI")
_SEVEN_F64 = struct.Struct("<7d")


def encode_tf_message(transforms) -> bytes:
    """tf2_msgs/msg/TFMessage, a sequence of geometry_msgs/TransformStamped (which the flat codec does not
    take): ``transforms`` holds (sec, nanosec, frame_id, child_frame_id, tx, ty, tz, qx, qy, qz, qw) each.
    The same wire rules as ``Codec.encode`` (alignment from the end of the encapsulation header)."""
    buf = bytearray(ENCAPSULATION)
    buf += _U32.pack(len(transforms))

    def align(n):
        buf.extend(b"\0" * (-(len(buf) - 4) % n))
    for sec, nsec, parent, child, *values in transforms:
        align(4)
        buf += _TIME.pack(sec, nsec)
        for name in (parent, child):
            raw = name.encode() + b"\0"
            align(4)
            buf += _U32.pack(len(raw)) + raw
        align(8)
        buf += _SEVEN_F64.pack(*values)
    return bytes(buf)
