"""BehaviorTree.CPP v4 XML (docs/design.md §7): `write_xml`, `read_xml`, `read_xml_text`."""

from __future__ import annotations

from btsynth.bt.xml_read import read_xml, read_xml_text
from btsynth.bt.xml_write import collect_models, collect_subtrees, write_xml

__all__ = ["write_xml", "read_xml", "read_xml_text", "collect_models", "collect_subtrees"]
