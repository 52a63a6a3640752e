"""The run's own DDS partition: no writer outside the run reaches its nodes; every reader still hears it.

Fast DDS matches a writer and a reader only when they share a partition name. The launcher writes a
profiles file (one ``data_writer`` and one ``data_reader`` profile per topic of the schedule, named after
the topic, as rmw_fastrtps looks them up) and hands it to every node in ``FASTRTPS_DEFAULT_PROFILES_FILE``:

- the nodes' readers are in the run's partition only (``rocket_twin_<16 hex digits>``, new for each run),
  so a foreign participant on the domain (someone's node publishing on ``/rocket/aero_loads``, a second
  run, a replay) does not match them and none of its messages is delivered;
- the nodes' writers are in the run's partition and in the default one (the ``partitions`` property
  ``;rocket_twin_...``: the empty name is the default partition), so an ordinary subscriber (rclpy,
  rosbag2, Foxglove, a navigation stack) hears every topic as before.

What it protects: the run's data from accidental cross-talk. It is not security: a process that reads the
profiles file (or the nodes' environment) can join the partition. Authenticated, access-controlled DDS
needs the DDS security plugins, which the Fast DDS build on PyPI (2.14.5) does not carry.

A user's own profiles file (``FASTRTPS_DEFAULT_PROFILES_FILE`` set when the run starts) is kept: the run's
profiles are added to a copy of it.
"""
from __future__ import annotations

import secrets
import xml.etree.ElementTree as ET
from pathlib import Path

from rocket_core.config import ConfigError
from rocket_core.schedule import TOPICS

NS = "http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"
ENV = "FASTRTPS_DEFAULT_PROFILES_FILE"
PREFIX = "rocket_twin_"


def new_partition() -> str:
    return PREFIX + secrets.token_hex(8)


def _profiles(partition: str) -> list:
    out = []
    for name in sorted({t.name for t in TOPICS.values()}):
        w = ET.Element(f"{{{NS}}}data_writer", profile_name=name)
        prop = ET.SubElement(ET.SubElement(ET.SubElement(w, f"{{{NS}}}propertiesPolicy"), f"{{{NS}}}properties"),
                             f"{{{NS}}}property")
        ET.SubElement(prop, f"{{{NS}}}name").text = "partitions"
        ET.SubElement(prop, f"{{{NS}}}value").text = ";" + partition        # the default partition, and the run's
        r = ET.Element(f"{{{NS}}}data_reader", profile_name=name)
        names = ET.SubElement(ET.SubElement(ET.SubElement(r, f"{{{NS}}}qos"), f"{{{NS}}}partition"), f"{{{NS}}}names")
        ET.SubElement(names, f"{{{NS}}}name").text = partition
        out += [w, r]
    return out


def profiles_xml(partition: str, base: Path | None = None) -> str:
    """The profiles file's text: the run's profiles, added to ``base`` (a user's profiles file) when given."""
    ET.register_namespace("", NS)
    if base is None:
        root = ET.Element(f"{{{NS}}}dds")
    else:
        try:
            root = ET.parse(base).getroot()
        except (OSError, ET.ParseError) as exc:
            raise ConfigError(f"{ENV}={base}: not a readable Fast DDS profiles file ({exc}); accepted: an XML "
                              f"file of Fast DDS profiles, or the variable unset") from exc
    profiles = root if root.tag == f"{{{NS}}}profiles" else root.find(f"{{{NS}}}profiles")
    if profiles is None:
        profiles = ET.SubElement(root, f"{{{NS}}}profiles")
    ours = {t.name for t in TOPICS.values()}
    clash = sorted(e.get("profile_name") for e in profiles if e.get("profile_name") in ours
                   and e.tag in (f"{{{NS}}}data_writer", f"{{{NS}}}data_reader", f"{{{NS}}}publisher",
                                 f"{{{NS}}}subscriber"))
    if clash:
        raise ConfigError(f"{ENV}={base}: it has profiles named after the run's topics ({', '.join(clash)}), which "
                          f"the run sets itself (its DDS partition); accepted: a profiles file without them")
    profiles.extend(_profiles(partition))
    return ET.tostring(root, encoding="unicode", xml_declaration=True)

