"""Pictures: SVG with the node labels (deterministic), PNG valid, `btsynth render`."""

from __future__ import annotations

import random
import struct
import xml.etree.ElementTree as ET

from test_bt_fixtures import lit, pick_place_spec
from test_xml import EXPECTED

from btsynth.bt import build
from btsynth.bt.layout import layout
from btsynth.bt.nodes import control
from btsynth.bt.randtree import random_tree
from btsynth.bt.render import png_bytes, svg_text
from btsynth_cli.main import main

SPEC = pick_place_spec()


def tree():
    return control("ReactiveFallback", build.condition(SPEC, lit("object_at(box, goal)").atom),
                   control("Parallel",
                           build.literal(SPEC, lit("not hand_empty")),
                           build.action(SPEC, "Place", ("box", "goal"))),
                   control("Sequence", build.action(SPEC, "Pick", ("box", "origin"))))


def test_svg_has_labels_symbols_and_is_deterministic():
    text = svg_text(tree())
    ET.fromstring(text)  # well-formed
    for label in ("object_at(box, goal)", "not hand_empty", "Place(box, goal)",
                  "Pick(box, origin)", "R?", "⇉", "→"):
        assert f">{label}</text>" in text
    assert text == svg_text(tree())
    assert text.count("<ellipse") == 2 and 'stroke-dasharray' in text


def test_layout_puts_children_below_and_does_not_overlap():
    lay = layout(random_tree(random.Random(5), 300))
    for parent, child in lay.edges:
        assert lay.boxes[child].y > lay.boxes[parent].y
    rows: dict = {}
    for box in lay.boxes:
        rows.setdefault(box.y, []).append((box.x - box.width / 2, box.x + box.width / 2))
    for spans in rows.values():
        spans.sort()
        assert all(a[1] <= b[0] for a, b in zip(spans, spans[1:]))
    assert all(0 <= b.x - b.width / 2 and b.x + b.width / 2 <= lay.width for b in lay.boxes)


def test_png_is_a_real_png():
    data = png_bytes(tree())
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", data[16:24])
    assert width > 300 and height > 100 and len(data) > 5000


def test_render_command_writes_svg_and_png(tmp_path, capsys):
    source = tmp_path / "t.xml"
    source.write_text(EXPECTED)
    assert main(["render", str(source), "-o", str(tmp_path / "t.svg")]) == 0
    assert "MoveTo(origin, goal)" in (tmp_path / "t.svg").read_text()
    assert main(["render", str(source), "-o", str(tmp_path / "t.png")]) == 0
    assert (tmp_path / "t.png").read_bytes()[:4] == b"\x89PNG"
    assert main(["render", str(source), "-o", str(tmp_path / "t.gif")]) == 2
    assert "must end in .svg or .png" in capsys.readouterr().err
    assert not (tmp_path / "t.gif").exists()
    assert main(["render", str(source), "-o", str(source)]) == 2  # never over an input
    assert source.read_text() == EXPECTED
