"""`btsynth validate`: the summary of a spec and of its grounding."""

from __future__ import annotations

from btsynth_cli.main import main
from tests.support.catalogue import pddl_pair
from tests.support.spec_examples import DESIGN_EXAMPLE, PICK_AND_PLACE


def validate(tmp_path, capsys, text):
    path = tmp_path / "spec.yaml"
    path.write_text(text)
    code = main(["validate", str(path)])
    return code, capsys.readouterr().out


def test_summary_of_the_complete_example(tmp_path, capsys):
    code, out = validate(tmp_path, capsys, PICK_AND_PLACE + "verify: {from: all}\n")
    assert code == 0
    lines = out.splitlines()
    assert lines[0] == "domain pick_and_place"
    assert "types (2): location, object" in lines
    assert "  location: origin, goal, charger" in lines
    assert "  MoveTo(from: location, to: location)  node MoveTo, duration 3, cost 2," \
           " failures: none" in lines
    assert "  Pick(o: object, l: location)  node Pick, duration 1, cost 1," \
           " failures: grasp_missed" in lines
    assert "ground skills: 16 reachable (of 16 instantiated)" in lines
    assert "ground atoms: 9 fluent (of 9 mentioned)" in lines
    assert "  recharge: when not battery_ok achieve battery_ok" in lines
    assert "disturbances (2, 4 ground):" in lines
    assert lines[-1] == "verify: from all, failures declared, disturbances declared"


def test_summary_flags_an_unreachable_goal(tmp_path, capsys):
    code, out = validate(tmp_path, capsys, DESIGN_EXAMPLE)
    assert code == 0 and "UNREACHABLE" in out and "(defaults)" in out


def test_summary_of_a_pddl_pair(capsys):
    assert main(["validate", *map(str, pddl_pair("blocksworld", "sussman"))]) == 0
    out = capsys.readouterr().out
    assert out.startswith("domain blocksworld (problem sussman)\n")
    assert "  pick-up(x: block)  node PickUp, duration 1, cost 1, failures: none" in out
