"""rosbag2-compatible MCAP writing, crash recovery, and reading a run back as a FlightResult.

Writer: profile ``ros2``, one ``ros2msg`` schema per type with the full dependency text
(as rosbag2's LocalMessageDefinitionSource builds it), ``cdr`` channels carrying
``offered_qos_profiles`` and ``topic_type_hash``, log time = publish time = sim time,
a ``rosbag2`` metadata record, and a ``metadata.yaml`` beside the file.
Reader: ``rosbags`` (AnyReader), an implementation independent of rclpy.
"""
from __future__ import annotations

import json
import os
import re
import struct
import sys
from pathlib import Path

import yaml
from mcap.well_known import MessageEncoding, Profile, SchemaEncoding
from mcap.writer import CompressionType, Writer

PRIMITIVES = {"bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32", "uint32",
              "int64", "uint64", "string", "wstring"}
FIELD_RE = re.compile(r"(?:^|\n)\s*([a-zA-Z0-9_/]+)(?:\[[^\]]*\])?\s+")
TYPE_RE = re.compile(r"^([a-zA-Z0-9_]+)/(?:msg/)?([a-zA-Z0-9_]+)$")


def share_dirs():
    pre = [p for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    return [os.path.join(p, "share") for p in pre] + [os.path.join(sys.prefix, "share")]


def msg_path(type_name: str, ext: str = ".msg") -> str:
    pkg, name = TYPE_RE.match(type_name).groups()
    for d in share_dirs():
        p = os.path.join(d, pkg, "msg", name + ext)
        if os.path.exists(p):
            return p
    raise FileNotFoundError(f"message definition of {type_name} not found under {share_dirs()}")


def _strip_comments(text: str) -> str:
    return "\n".join(line.split("#")[0] for line in text.splitlines())


def full_text(type_name: str) -> str:
    """The complete ros2msg definition: root text, then each dependency once, alphabetical."""
    seen = set()

    def rec(tn):
        text = Path(msg_path(tn)).read_text()
        pkg = TYPE_RE.match(tn).group(1)
        deps = {t if "/" in t else f"{pkg}/{t}" for t in FIELD_RE.findall(_strip_comments(text))
                if t not in PRIMITIVES and not t.isupper()}
        deps = {d for d in deps if TYPE_RE.match(d)}
        out = text
        for dep in sorted(deps):
            if dep not in seen:
                seen.add(dep)
                out += "\n" + "=" * 80 + "\nMSG: " + dep + "\n" + rec(dep)
        return out
    return rec(type_name)


def type_hash(type_name: str) -> str:
    try:
        return json.loads(Path(msg_path(type_name, ".json")).read_text())["type_hashes"][0]["hash_string"]
    except (FileNotFoundError, KeyError, IndexError):
        return ""


# where the stamp sits in a message that does not start with one: a TFMessage's first transform's
# header follows the sequence's count (the twin's TF messages are never empty)
STAMP_OFFSET = {"tf2_msgs/msg/TFMessage": 8}


def stamp_ns(data: bytes, type_name: str = "") -> int:
    """Sim time [ns] of a CDR message whose first field is a Time (Header.stamp or Clock.clock), or of a
    type in STAMP_OFFSET."""
    sec, nsec = struct.unpack_from("<iI", data, STAMP_OFFSET.get(type_name, 4))
    return sec * 1_000_000_000 + nsec


def bag_metadata(file_name: str, topics: dict, first_ns: int, last_ns: int, custom_data: dict) -> dict:
    """rosbag2's metadata (version 9) of one MCAP file: topics maps name -> (type, offered QoS YAML, count)."""
    total = sum(n for _, _, n in topics.values())
    return {"rosbag2_bagfile_information": {
        "version": 9, "storage_identifier": "mcap", "relative_file_paths": [file_name],
        "duration": {"nanoseconds": last_ns - first_ns},
        "starting_time": {"nanoseconds_since_epoch": first_ns},
        "message_count": total,
        "topics_with_message_count": [
            {"topic_metadata": {"name": t, "type": ty, "serialization_format": "cdr", "offered_qos_profiles": qos,
                                "type_description_hash": type_hash(ty)},
             "message_count": n} for t, (ty, qos, n) in topics.items()],
        "compression_format": "", "compression_mode": "",
        "files": [{"path": file_name, "starting_time": {"nanoseconds_since_epoch": first_ns},
                   "duration": {"nanoseconds": last_ns - first_ns}, "message_count": total}],
        "custom_data": dict(custom_data), "ros_distro": "jazzy"}}


class BagWriter:
    """MCAP writer of a run folder ``<dir>/<name>.mcap`` + ``metadata.yaml``."""

    def __init__(self, directory: Path, name: str, chunk_size: int = 262144):
        self.dir = Path(directory)
        self.dir.mkdir(parents=True, exist_ok=True)
        self.path = self.dir / f"{name}.mcap"
        self._f = open(self.path, "wb")
        self._w = Writer(self._f, chunk_size=chunk_size, compression=CompressionType.ZSTD)
        self._w.start(profile=Profile.ROS2, library="rocket-twin recorder")
        self._schemas = {}
        self._channels = {}
        self.counts = {}
        self.first_ns = None
        self.last_ns = 0
        self._seq = 0
        self.closed = False
        self.custom_data = {}          # rosbag2's custom_data (string -> string): the run's ROS domain
        self.rejected = {}             # topic -> messages not recorded (a negative or unreadable stamp)

    def add_topic(self, topic: str, type_name: str, qos_yaml: str):
        if type_name not in self._schemas:
            self._schemas[type_name] = self._w.register_schema(
                name=type_name, encoding=SchemaEncoding.ROS2, data=full_text(type_name).encode())
        self._channels[topic] = self._w.register_channel(
            topic=topic, message_encoding=MessageEncoding.CDR, schema_id=self._schemas[type_name],
            metadata={"offered_qos_profiles": qos_yaml, "topic_type_hash": type_hash(type_name)})
        self.counts[topic] = 0
        self._types = getattr(self, "_types", {})
        self._types[topic] = (type_name, qos_yaml)

    def write(self, topic: str, data: bytes, log_ns: int | None = None) -> bool:
        """Record one message at its log time (the header stamp unless given). A message whose time is negative,
        beyond 2^63 ns or unreadable (a foreign sender's) is not recorded: counted in ``rejected``, False."""
        try:
            t = stamp_ns(data, self._types[topic][0]) if log_ns is None else int(log_ns)
        except (struct.error, TypeError, ValueError):
            t = -1
        if not 0 <= t < 2 ** 63:
            self.rejected[topic] = self.rejected.get(topic, 0) + 1
            return False
        self._w.add_message(self._channels[topic], log_time=t, publish_time=t, data=data, sequence=self._seq)
        self._seq += 1
        if self._seq % 200 == 0:
            self._f.flush()      # completed chunks reach the disk: a killed recorder loses little
        self.counts[topic] += 1
        self.first_ns = t if self.first_ns is None else min(self.first_ns, t)
        self.last_ns = max(self.last_ns, t)
        return True

    def metadata(self) -> dict:
        return bag_metadata(self.path.name, {t: (self._types[t][0], self._types[t][1], n) for t, n in self.counts.items()},
                            self.first_ns or 0, self.last_ns, self.custom_data)

    def close(self):
        if self.closed:
            return
        self.closed = True
        meta = self.metadata()
        self._w.add_metadata("rosbag2", {"serialized_metadata": yaml.safe_dump(meta, sort_keys=False)})
        self._w.finish()
        self._f.flush()
        self._f.close()
        (self.dir / "metadata.yaml").write_text(yaml.safe_dump(meta, sort_keys=False))


def complete_records(path: Path) -> tuple:
    """(schemas by id, channels by id, messages, the exception that ended the read or None) of an MCAP file,
    every complete record up to any damage (a file cut short: a killed writer)."""
    from mcap.records import Channel, Message, Schema
    from mcap.stream_reader import StreamReader
    schemas, channels, messages, cut = {}, {}, [], None
    with open(path, "rb") as f:
        try:
            for rec in StreamReader(f, skip_magic=False).records:
                if isinstance(rec, Schema):
                    schemas[rec.id] = rec
                elif isinstance(rec, Channel):
                    channels[rec.id] = rec
                elif isinstance(rec, Message):
                    messages.append(rec)
        except Exception as exc:  # noqa: BLE001 - the truncated tail (any record half written)
            cut = exc
    return schemas, channels, messages, cut


def recover(path: Path, topics=None, out: Path | None = None, custom_data: dict | None = None) -> int:
    """Rewrite a truncated MCAP file (writer killed) into a valid one; returns the complete messages it held.

    Every complete record up to the damage is kept; the incomplete tail is dropped. The file gets the
    rosbag2 metadata record, and ``metadata.yaml`` is written beside it, as a recorder's close writes them
    (``custom_data``: rosbag2's custom data, such as the run's ROS domain). ``topics``: keep only these (all
    when None); ``out``: write there instead of replacing the file (no metadata.yaml then).
    """
    path = Path(path)
    schemas, channels, messages, _ = complete_records(path)
    held = sum(1 for m in messages if m.channel_id in channels)
    if topics is not None:
        channels = {k: c for k, c in channels.items() if c.topic in topics}
    target = Path(out) if out is not None else path
    tmp = target.with_suffix(".recovered")
    counts = {k: 0 for k in channels}
    first = last = None
    with open(tmp, "wb") as f:
        w = Writer(f, compression=CompressionType.ZSTD)
        w.start(profile=Profile.ROS2, library="rocket-twin recover")
        sid = {k: w.register_schema(s.name, s.encoding, s.data) for k, s in schemas.items()}
        cid = {k: w.register_channel(c.topic, c.message_encoding, sid.get(c.schema_id, 0), c.metadata)
               for k, c in channels.items()}
        for m in messages:
            if m.channel_id in cid:
                w.add_message(cid[m.channel_id], m.log_time, m.data, m.publish_time, m.sequence)
                counts[m.channel_id] += 1
                first = m.log_time if first is None else min(first, m.log_time)
                last = m.log_time if last is None else max(last, m.log_time)
        meta = bag_metadata(target.name, {c.topic: (schemas[c.schema_id].name if c.schema_id in schemas else "",
                                                    c.metadata.get("offered_qos_profiles", ""), counts[k])
                                          for k, c in channels.items()}, first or 0, last or 0, custom_data or {})
        w.add_metadata("rosbag2", {"serialized_metadata": yaml.safe_dump(meta, sort_keys=False)})
        w.finish()
    tmp.replace(target)
    if out is None:
        (path.parent / "metadata.yaml").write_text(yaml.safe_dump(meta, sort_keys=False))
    return held


def is_complete(path: Path) -> bool:
    """True when the file ends with the MCAP footer magic."""
    with open(path, "rb") as f:
        f.seek(0, 2)
        if f.tell() < 16:
            return False
        f.seek(-8, 2)
        return f.read(8) == b"\x89MCAP0\r\n"
