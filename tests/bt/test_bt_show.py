"""`btsynth show`: indented text with symbols; negations visible."""

from __future__ import annotations

from btsynth.bt.nodes import control
from btsynth.bt.show import show_text
from btsynth.synth import idioms as build
from btsynth_cli.main import main
from tests.support.pick_place import PICK_PLACE_XML, lit, pick_place_spec

SPEC = pick_place_spec()


def test_show_text_symbols_and_negation():
    tree = control("Parallel", build.literal(SPEC, lit("not hand_empty")),
                   control("Fallback", build.action(SPEC, "Pick", ("box", "origin"))),
                   success_count="1")
    assert show_text(tree) == ("⇉ Parallel(success_count=1)\n"
                               "  not (hand_empty)\n"
                               "  ? Fallback\n"
                               "    [Pick(box, origin)]\n")
    assert "{_skill=Pick}" in show_text(tree, with_meta=True)


def test_show_command(tmp_path, capsys):
    path = tmp_path / "t.xml"
    path.write_text(PICK_PLACE_XML)
    assert main(["show", str(path)]) == 0
    out = capsys.readouterr().out
    assert out.splitlines() == ["R? ReactiveFallback", "  (robot_at(goal))",
                                "  R→ ReactiveSequence", "    (robot_at(origin))",
                                "    not (holding(box))", "    [MoveTo(origin, goal)]"]


def test_show_bad_file_exits_2_with_line(tmp_path, capsys):
    path = tmp_path / "bad.xml"
    path.write_text('<root BTCPP_format="4">\n<BehaviorTree ID="M">\n<Nope/>\n'
                    '</BehaviorTree>\n</root>\n')
    assert main(["show", str(path)]) == 2
    assert f"{path}:3: unknown node Nope" in capsys.readouterr().err
