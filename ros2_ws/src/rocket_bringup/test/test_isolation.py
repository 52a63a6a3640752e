"""The run's DDS partition profiles (rocket_bringup.isolation): one writer and one reader profile per topic
of the schedule, the writers in the default partition and the run's, the readers in the run's only; a
user's own profiles file is kept; one that cannot be used is refused naming the variable and the file.
What the partition does on the wire is shown by the graph tests (a foreign node's messages never reach
the run; an ordinary subscriber hears every topic)."""
import xml.etree.ElementTree as ET

import pytest

from rocket_bringup import isolation
from rocket_core.config import ConfigError
from rocket_core.schedule import TOPICS

NS = {"d": isolation.NS}


def _profiles(text: str):
    root = ET.fromstring(text)
    writers = {e.get("profile_name"): e for e in root.iterfind(".//d:data_writer", NS)}
    readers = {e.get("profile_name"): e for e in root.iterfind(".//d:data_reader", NS)}
    return root, writers, readers


def test_every_topic_has_a_writer_in_both_partitions_and_a_reader_in_the_runs_only():
    part = isolation.new_partition()
    assert part.startswith("rocket_twin_") and len(part) == len("rocket_twin_") + 16
    assert isolation.new_partition() != part          # a new one for each run
    _, writers, readers = _profiles(isolation.profiles_xml(part))
    names = {t.name for t in TOPICS.values()}
    assert set(writers) == names and set(readers) == names
    for name in names:
        prop = writers[name].find(".//d:property", NS)
        assert (prop.findtext("d:name", namespaces=NS), prop.findtext("d:value", namespaces=NS)) == \
            ("partitions", ";" + part)            # '' (the default partition) and the run's
        assert [n.text for n in readers[name].iterfind(".//d:partition/d:names/d:name", NS)] == [part]


def test_a_users_profiles_file_is_kept(tmp_path):
    own = tmp_path / "mine.xml"
    own.write_text(f'<?xml version="1.0"?><dds xmlns="{isolation.NS}"><profiles>'
                   '<participant profile_name="mine" is_default_profile="true"><rtps><name>x</name></rtps>'
                   '</participant></profiles></dds>')
    root, writers, readers = _profiles(isolation.profiles_xml("rocket_twin_0123456789abcdef", own))
    assert root.find(".//d:participant", NS).get("profile_name") == "mine"
    assert len(writers) == len(readers) == len({t.name for t in TOPICS.values()})


def test_a_profiles_file_that_cannot_be_used_is_refused(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_bytes(b"\xf5\x00 not xml")
    with pytest.raises(ConfigError, match=r"FASTRTPS_DEFAULT_PROFILES_FILE=.*bad.xml: not a readable Fast DDS"):
        isolation.profiles_xml("rocket_twin_0", bad)
    clash = tmp_path / "clash.xml"
    clash.write_text(f'<dds xmlns="{isolation.NS}"><profiles><data_writer profile_name="/rocket/state"/>'
                     '</profiles></dds>')
    with pytest.raises(ConfigError, match=r"profiles named after the run's topics \(/rocket/state\)"):
        isolation.profiles_xml("rocket_twin_0", clash)
    with pytest.raises(ConfigError, match="not a readable"):
        isolation.profiles_xml("rocket_twin_0", tmp_path / "missing.xml")
