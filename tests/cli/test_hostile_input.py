"""Errors on hostile or mismatched input name the file and line, in one short line: a tree
for another domain, an object the domain lacks, a tree given where the spec goes."""

from __future__ import annotations

from btsynth_cli.main import main
from tests.support.catalogue import DOMAINS_DIR, TREES_DIR, spec_path

TREE = TREES_DIR / "two_rooms_rldc.xml"


def run_cli(capsys, *argv) -> tuple[int, str]:
    code = main([str(a) for a in argv])
    return code, capsys.readouterr().err


def line_of(path, fragment: str) -> int:
    return next(i for i, line in enumerate(path.read_text().splitlines(), 1) if fragment in line)


def test_a_tree_for_another_domain_is_refused_at_the_first_foreign_node(capsys):
    code, err = run_cli(capsys, "verify", DOMAINS_DIR / "pick_place.yaml", TREE)
    first = min(line_of(TREE, "<LightOn"), line_of(TREE, "<RobotAt"), line_of(TREE, "<DoorOpen"))
    assert code == 2
    assert err.startswith(f"{TREE}:{first}: node RobotAt (predicate robot_at) needs ports (l)")
    assert len(err.splitlines()) == 1 and len(err) < 200


def test_a_condition_the_domain_lacks_is_refused_at_its_node(tmp_path, capsys):
    tree = tmp_path / "tree.xml"
    tree.write_text(TREE.read_text().replace('<RobotAt r="room_b" name="robot_at(room_b)"/>',
                                             '<LightOn/>').replace("LightOn", "Lamp"))
    spec = tmp_path / "spec.yaml"
    spec.write_text(spec_path("two_rooms").read_text().replace("light_on", "lamp_on"))
    code, err = run_cli(capsys, "verify", spec, tree)
    assert code == 2
    assert err.startswith(f"{tree}:{line_of(tree, '<Lamp')}: condition Lamp is not a "
                          "predicate node of domain two_rooms")


def test_an_object_the_domain_lacks_is_refused_at_its_node(tmp_path, capsys):
    tree = tmp_path / "tree.xml"
    text = TREE.read_text()
    tree.write_text(text.replace('r="room_b"', 'r="attic"', 1))
    code, err = run_cli(capsys, "verify", spec_path("two_rooms"), tree)
    assert code == 2
    assert err.startswith(f"{tree}:{line_of(tree, 'attic')}: ")
    assert "'attic' is not an object of domain two_rooms" in err


def test_a_tree_given_where_the_spec_goes_is_named_not_pasted(capsys):
    code, err = run_cli(capsys, "verify", TREE, spec_path("two_rooms"))
    assert code == 2
    assert err == f"{TREE}:1: expected a YAML spec, found XML (a behavior tree given where " \
                  "the domain goes?)\n"
