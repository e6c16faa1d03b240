"""A reader of Groot2 replay files (`.btlog`), written from BehaviorTree.CPP's documented
FileLogger2 layout, independent of btsynth's own code:

    "BTCPP4-FileLogger2"  18 bytes, then 1 protocol byte
    uint32 N              little-endian: the size of the tree XML
    N bytes               the tree as XML, every node with its `_uid`
    int64                 the first timestamp, microseconds since the epoch
    9-byte records        6 bytes microseconds since the first timestamp, uint16 node UID,
                          1 byte the node's new status (0 IDLE 1 RUNNING 2 SUCCESS 3 FAILURE)
"""

from __future__ import annotations

import struct
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

MAGIC = b"BTCPP4-FileLogger2"
STATUS_NAMES = {0: "IDLE", 1: "RUNNING", 2: "SUCCESS", 3: "FAILURE", 4: "SKIPPED"}


@dataclass(frozen=True)
class Transition:
    microseconds: int
    uid: int
    status: str


@dataclass(frozen=True)
class Btlog:
    protocol: int
    xml: str
    first_timestamp: int
    transitions: tuple[Transition, ...]

    def nodes(self) -> dict[int, ET.Element]:
        """UID -> element of the tree XML."""
        tree = ET.fromstring(self.xml).find("BehaviorTree")
        assert tree is not None
        return {int(e.attrib["_uid"]): e for e in tree.iter() if "_uid" in e.attrib}

    def root_uid(self) -> int:
        tree = ET.fromstring(self.xml).find("BehaviorTree")
        assert tree is not None and len(tree) == 1
        return int(tree[0].attrib["_uid"])

    def statuses_of(self, uid: int) -> list[str]:
        return [t.status for t in self.transitions if t.uid == uid]


def read_btlog(path: str | Path) -> Btlog:
    data = Path(path).read_bytes()
    assert data[:len(MAGIC)] == MAGIC, data[:32]
    offset = len(MAGIC)
    protocol = data[offset]
    offset += 1
    (size,) = struct.unpack_from("<I", data, offset)
    offset += 4
    xml = data[offset:offset + size].decode("utf-8")
    offset += size
    (first,) = struct.unpack_from("<q", data, offset)
    offset += 8
    body = data[offset:]
    assert len(body) % 9 == 0, f"{len(body)} bytes of transitions is not whole 9-byte records"
    transitions = []
    for i in range(0, len(body), 9):
        record = body[i:i + 9]
        transitions.append(Transition(int.from_bytes(record[:6], "little"),
                                      int.from_bytes(record[6:8], "little"),
                                      STATUS_NAMES[record[8]]))
    return Btlog(protocol, xml, first, tuple(transitions))


def shape(element: ET.Element) -> tuple:
    """An element without BehaviorTree.CPP's bookkeeping attributes (`_uid`, `_fullpath`),
    as nested tuples (tag, attributes, children), for comparing two trees; a node without a
    name is named by its ID, as BehaviorTree.CPP names it."""
    attributes = dict(element.attrib)
    attributes.setdefault("name", element.tag)
    attributes = tuple(sorted((k, v) for k, v in attributes.items()
                              if k not in ("_uid", "_fullpath")))
    return (element.tag, attributes, tuple(shape(child) for child in element))


def check_wellformed(log: Btlog, expected_tree_xml: str) -> None:
    """The log's tree is `expected_tree_xml`'s main tree, its timestamps never go back, and
    every transition names a node of that tree."""
    embedded = ET.fromstring(log.xml).find("BehaviorTree")
    expected = ET.fromstring(expected_tree_xml).find("BehaviorTree")
    assert embedded is not None and expected is not None
    assert [shape(c) for c in embedded] == [shape(c) for c in expected]
    times = [t.microseconds for t in log.transitions]
    assert times == sorted(times)
    uids = set(log.nodes())
    assert log.transitions, "no transition recorded"
    assert {t.uid for t in log.transitions} <= uids
