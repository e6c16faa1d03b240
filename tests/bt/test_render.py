"""Pictures: SVG with the node labels (deterministic), PNG valid and sized, `btsynth render`."""

from __future__ import annotations

import struct
import xml.etree.ElementTree as ET

from btsynth.bt import render as pictures
from btsynth.bt.layout import LEFT_RIGHT, TOP_DOWN, layout
from btsynth.bt.nodes import Category, Node, control
from btsynth.bt.render import png_bytes, png_notes, png_of_layout, png_size, svg_text
from btsynth.synth import idioms as build
from btsynth_cli.main import main
from tests.support.pick_place import PICK_PLACE_XML, lit, pick_place_spec

SPEC = pick_place_spec()
SVG = "{http://www.w3.org/2000/svg}"


def tree():
    return control("ReactiveFallback", build.condition(SPEC, lit("object_at(box, goal)").atom),
                   control("Parallel",
                           build.literal(SPEC, lit("not hand_empty")),
                           build.action(SPEC, "Place", ("box", "goal"))),
                   control("Sequence", build.action(SPEC, "Pick", ("box", "origin"))))


def wide_tree(leaves: int = 60) -> Node:
    return control("Sequence", *(Node("Step", Category.ACTION, name=f"step_{i:02d}")
                                 for i in range(leaves)))


def _groups(text: str, cls: str):
    return [g for g in ET.fromstring(text).iter(f"{SVG}g") if g.get("class") == cls]


def _node_labels(text: str) -> list[str]:
    return [g.find(f"{SVG}text").text for g in _groups(text, "node")]


def _png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def test_svg_has_labels_symbols_and_is_deterministic():
    text = svg_text(tree())
    labels = _node_labels(text)
    assert labels == ["R?", "object_at(box, goal)", "⇉", "not hand_empty", "Place(box, goal)",
                      "→", "Pick(box, origin)"]  # pre-order, every node once
    assert text == svg_text(tree())
    nodes = _groups(text, "node")
    ellipses = [g for g in nodes if g.find(f"{SVG}ellipse") is not None]
    assert len(ellipses) == 2
    dashed = [g for g in ellipses if g.find(f"{SVG}ellipse").get("stroke-dasharray")]
    assert [g.find(f"{SVG}text").text for g in dashed] == ["not hand_empty"]


def test_svg_legend_lists_only_what_the_tree_uses():
    legend = _groups(svg_text(tree()), "legend")[0]
    texts = [t.text for t in legend.iter(f"{SVG}text")]
    for expected in ("sequence", "parallel", "reactive fallback", "condition",
                     "negated condition", "action"):
        assert expected in texts
    assert "fallback" not in texts and "decorator" not in texts  # none in this tree


def test_svg_of_a_wide_tree_keeps_every_label_and_is_left_right():
    text = svg_text(wide_tree())
    assert _node_labels(text) == ["→"] + [f"step_{i:02d}" for i in range(60)]
    root = ET.fromstring(text)
    assert float(root.get("height")) > float(root.get("width"))
    assert svg_text(wide_tree(), TOP_DOWN) != text


def test_png_is_a_real_png_sized_for_readable_labels():
    lay = layout(tree())
    size = png_size(lay)
    assert not size.reduced and size.label_px >= pictures.MIN_LABEL_PX
    data = png_bytes(tree())
    assert _png_size(data) == (size.width, size.height)
    assert (size.width, size.height) == (round(lay.width * pictures.PNG_SCALE),
                                         round(lay.height * pictures.PNG_SCALE))
    assert png_notes(lay, size) == ()


def test_png_over_the_pixel_cap_is_scaled_down_and_says_so(monkeypatch):
    monkeypatch.setattr(pictures, "MAX_PNG_MEGAPIXELS", 0.25)
    lay = layout(wide_tree(), LEFT_RIGHT)
    size = png_size(lay)
    assert size.reduced and size.width * size.height <= 0.25e6 * 1.01
    assert abs(size.width / size.height - lay.width / lay.height) < 0.02
    assert _png_size(png_of_layout(lay, size)) == (size.width, size.height)
    (note,) = png_notes(lay, size)
    assert "0.25 megapixels" in note and f"{size.width}x{size.height} px" in note


def test_render_command_writes_svg_and_png(tmp_path, capsys):
    source = tmp_path / "t.xml"
    source.write_text(PICK_PLACE_XML)
    assert main(["render", str(source), "-o", str(tmp_path / "t.svg")]) == 0
    assert "MoveTo(origin, goal)" in _node_labels((tmp_path / "t.svg").read_text())
    assert main(["render", str(source), "-o", str(tmp_path / "t.png")]) == 0
    assert (tmp_path / "t.png").read_bytes()[:4] == b"\x89PNG"
    assert capsys.readouterr().err == ""
    assert main(["render", str(source), "-o", str(tmp_path / "t.gif")]) == 2
    assert "must end in .svg or .png" in capsys.readouterr().err
    assert not (tmp_path / "t.gif").exists()
    assert main(["render", str(source), "-o", str(source)]) == 2  # never over an input
    assert source.read_text() == PICK_PLACE_XML


def test_render_command_layout_flag(tmp_path, capsys):
    source = tmp_path / "t.xml"
    source.write_text(PICK_PLACE_XML)
    outputs = {}
    for choice in ("auto", "top-down", "left-right"):
        target = tmp_path / f"{choice}.svg"
        assert main(["render", str(source), "-o", str(target), "--layout", choice]) == 0
        outputs[choice] = target.read_text()
    assert outputs["auto"] == outputs["top-down"] != outputs["left-right"]
    assert main(["render", str(source), "-o", str(tmp_path / "x.svg"), "--layout", "up"]) == 2
    assert "invalid choice" in capsys.readouterr().err
    assert not (tmp_path / "x.svg").exists()


def test_render_command_reports_a_reduced_png(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(pictures, "MAX_PNG_MEGAPIXELS", 0.05)
    source = tmp_path / "t.xml"
    source.write_text(PICK_PLACE_XML)
    assert main(["render", str(source), "-o", str(tmp_path / "t.png")]) == 0
    err = capsys.readouterr().err
    assert err.startswith("btsynth: picture of ") and "exceeds the PNG limit" in err
    width, height = _png_size((tmp_path / "t.png").read_bytes())
    assert width * height <= 0.05e6 * 1.01


def test_png_draws_dollar_signs_literally(monkeypatch):
    """Names are text, not matplotlib mathtext: `$\\frac{$` (unbalanced mathtext) must not
    raise, and no label is parsed as math."""
    from matplotlib.axes import Axes

    calls = []
    real_text = Axes.text

    def recording_text(self, x, y, s, *args, **kwargs):
        calls.append((s, kwargs.get("parse_math", True), kwargs.get("usetex")))
        return real_text(self, x, y, s, *args, **kwargs)

    monkeypatch.setattr(Axes, "text", recording_text)
    names = ("$\\frac{$", "$x^2$", "cost $5", "\\$")
    hostile = control("Sequence", *(Node("Step", Category.ACTION, name=n) for n in names))
    data = png_bytes(hostile)
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    drawn = {s for s, _, _ in calls}
    assert set(names) <= drawn
    assert all(parse_math is False and usetex is False for _, parse_math, usetex in calls)
