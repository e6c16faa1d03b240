"""`btsynth check`: the manifest, regeneration and diff, verification, and `--update`."""

from __future__ import annotations

import shutil
import textwrap
from pathlib import Path

import pytest
import yaml

from btsynth.app import check as gate
from btsynth.domain.load import load_domain
from btsynth.errors import InputError
from btsynth.task.ground import ground
from btsynth_cli.main import main
from tests.support.catalogue import REPO, spec_path

TWO_ROOMS_MANIFEST = """\
domains: ../domains
trees:
  - tree: two_rooms.backchain.xml
    domain: two_rooms.yaml
    generate: {method: backchain}
    picture: two_rooms.backchain.svg
  - tree: two_rooms.planner.xml
    domain: two_rooms.yaml
    generate: {method: planner, shape: rldc}
reports:
  - report: two_rooms.compare.md
    domain: two_rooms.yaml
    runs: 5
"""


def _layout(root: Path, manifest: str) -> Path:
    """root/domains/two_rooms.yaml and root/generated/manifest.yaml."""
    domains = root / "domains"
    domains.mkdir(parents=True)
    shutil.copy(spec_path("two_rooms"), domains / "two_rooms.yaml")
    generated = root / "generated"
    generated.mkdir()
    (generated / "manifest.yaml").write_text(manifest)
    return generated


@pytest.fixture(scope="module")
def updated_gate(tmp_path_factory) -> Path:
    """A two-rooms gate after one `check --update` (copied by each test that changes it)."""
    root = tmp_path_factory.mktemp("gate")
    assert main(["check", str(_layout(root, TWO_ROOMS_MANIFEST)), "--update"]) == 0
    return root


def _gate(tmp_path: Path, template: Path | None = None, manifest: str = TWO_ROOMS_MANIFEST
          ) -> Path:
    """A fresh copy of the updated gate, or (no template) a gate with nothing generated yet."""
    if template is None:
        return _layout(tmp_path, manifest)
    shutil.copytree(template, tmp_path, dirs_exist_ok=True)
    return tmp_path / "generated"


def test_update_writes_every_generated_file_and_check_passes(tmp_path, updated_gate, capsys):
    generated = _gate(tmp_path, updated_gate)
    names = sorted(p.name for p in generated.iterdir())
    assert names == ["manifest.yaml", "two_rooms.backchain.svg", "two_rooms.backchain.xml",
                     "two_rooms.compare.md", "two_rooms.planner.xml"]
    capsys.readouterr()
    assert main(["check", str(generated)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("ok   two_rooms.backchain.xml (generated backchain; from init, "
                             "failures declared, disturbances declared): reaches the goal "
                             "from 1 of 1 start states")
    assert out[-1] == "2 tree(s) checked: all identical to their regeneration and converging"


def test_update_is_deterministic(tmp_path, updated_gate):
    generated = _gate(tmp_path, updated_gate)
    first = {p.name: p.read_bytes() for p in generated.glob("*.xml")}
    first.update({p.name: p.read_bytes() for p in generated.glob("*.svg")})
    assert main(["check", str(generated), "--update"]) == 0
    again = {p.name: p.read_bytes() for p in generated.glob("*.xml")}
    again.update({p.name: p.read_bytes() for p in generated.glob("*.svg")})
    assert again == first


def test_hand_edited_tree_fails_with_a_unified_diff(tmp_path, updated_gate, capsys):
    generated = _gate(tmp_path, updated_gate)
    tree = generated / "two_rooms.backchain.xml"
    text = tree.read_text()
    edited = text.replace("<ReactiveFallback", "<Fallback", 1).replace(
        "</ReactiveFallback>", "</Fallback>", 1)
    assert edited != text
    tree.write_text(edited)
    capsys.readouterr()
    assert main(["check", str(generated)]) == 1
    out = capsys.readouterr().out
    assert "FAIL two_rooms.backchain.xml" in out
    assert "--- two_rooms.backchain.xml (checked in)" in out
    assert "+++ two_rooms.backchain.xml (regenerated)" in out
    assert "\n-" in out and "\n+" in out
    assert "1 later tree(s) not checked" in out


def test_repository_tree_edited_by_hand_fails(tmp_path, capsys):
    copy = tmp_path / "generated"
    shutil.copytree(REPO / "generated", copy)
    first = gate.load_manifest(copy, REPO / "domains").trees[0]
    path = copy / first.tree
    path.write_text(path.read_text().replace('name="', 'name="edited ', 1))
    capsys.readouterr()
    assert main(["check", str(copy), "--domains", str(REPO / "domains")]) == 1
    out = capsys.readouterr().out
    assert f"--- {first.tree} (checked in)" in out and 'name="edited ' in out


# Two rooms where opening the door switches the light off (they share a circuit): the
# checked-in tree opens the door last, right before GoThrough, which then fails at start.
OPEN_DOOR_EFFECTS = "effects: [door_open]"
CHANGED_OPEN_DOOR_EFFECTS = "effects: [door_open, not light_on]"


def test_changed_skill_effect_makes_checked_in_tree_fail(tmp_path, updated_gate, capsys):
    generated = _gate(tmp_path, updated_gate)
    spec = tmp_path / "domains" / "two_rooms.yaml"
    text = spec.read_text()
    assert text.count(OPEN_DOOR_EFFECTS) == 1
    spec.write_text(text.replace(OPEN_DOOR_EFFECTS, CHANGED_OPEN_DOOR_EFFECTS))
    capsys.readouterr()
    assert main(["check", str(generated)]) == 1
    out = capsys.readouterr().out
    assert out.startswith("FAIL two_rooms.backchain.xml")
    assert "two_rooms.backchain.xml: does not converge (from init, failures declared, " \
           "disturbances declared):" in out
    assert "dead end" in out
    assert "shortest counterexample run:" in out
    assert "OpenDoor" in out.split("shortest counterexample run:")[1]


# Pick and place with one-way paths: driving from A to B closes the way back from B to A.
MOVE_TO_EFFECTS = "effects: [robot_at(to), not robot_at(from)]"
ONE_WAY_MOVE_TO_EFFECTS = "effects: [robot_at(to), not robot_at(from), not path(to, from)]"


def test_repository_tree_fails_when_its_domain_changes(tmp_path, capsys):
    domains = tmp_path / "domains"
    shutil.copytree(REPO / "domains", domains)
    spec = domains / "pick_place.yaml"
    text = spec.read_text()
    assert text.count(MOVE_TO_EFFECTS) == 1
    spec.write_text(text.replace(MOVE_TO_EFFECTS, ONE_WAY_MOVE_TO_EFFECTS))
    copy = tmp_path / "generated"
    shutil.copytree(REPO / "generated", copy)
    manifest = yaml.safe_load((copy / "manifest.yaml").read_text())
    manifest["trees"] = [t for t in manifest["trees"] if t["domain"] == "pick_place.yaml"]
    del manifest["reports"]
    (copy / "manifest.yaml").write_text(yaml.safe_dump(manifest))
    capsys.readouterr()
    assert main(["check", str(copy), "--domains", str(domains)]) == 1
    out = capsys.readouterr().out
    assert out.startswith("FAIL pick_place.backchain.xml")
    assert "pick_place.backchain.xml: does not converge" in out
    assert "shortest counterexample run:" in out


@pytest.mark.slow
def test_repository_passes(capsys):
    assert main(["check", str(REPO / "generated")]) == 0
    assert "all identical to their regeneration and converging" in capsys.readouterr().out


def test_hand_written_tree_is_verified_and_a_failure_stops_the_check(tmp_path, capsys):
    generated = _gate(tmp_path)
    hand = generated / "hand"
    hand.mkdir()
    assert main(["generate", str(tmp_path / "domains" / "two_rooms.yaml"), "--method",
                 "planner", "--shape", "sequence", "-o", str(hand / "plain.xml")]) == 0
    (generated / "manifest.yaml").write_text(textwrap.dedent("""\
        domains: ../domains
        trees:
          - tree: hand/plain.xml
            domain: two_rooms.yaml
          - tree: hand/never_checked.xml
            domain: two_rooms.yaml
        """))
    capsys.readouterr()
    assert main(["check", str(generated)]) == 1
    out = capsys.readouterr().out
    assert out.startswith("FAIL hand/plain.xml (hand-written; from init, failures declared, "
                          "disturbances declared)")
    assert "hand/plain.xml: does not converge" in out
    assert "shortest counterexample run:" in out
    assert "never_checked" not in out.split("check failed at")[0]


def test_weaker_regime_needs_a_reason_and_is_printed(tmp_path, capsys):
    manifest = textwrap.dedent("""\
        domains: ../domains
        trees:
          - tree: plain.xml
            domain: two_rooms.yaml
            verify: {failures: none, disturbances: none}
        """)
    generated = _gate(tmp_path, manifest=manifest)
    assert main(["generate", str(tmp_path / "domains" / "two_rooms.yaml"), "--method",
                 "planner", "--shape", "sequence", "-o", str(generated / "plain.xml")]) == 0
    capsys.readouterr()
    assert main(["check", str(generated)]) == 2
    err = capsys.readouterr().err
    assert "manifest.yaml:3: tree plain.xml: verify regime is weaker than its domain asks for " \
           "(failures none < declared; disturbances none < declared)" in err
    (generated / "manifest.yaml").write_text(
        manifest + '    weaker_because: "the good-weather baseline"\n')
    assert main(["check", str(generated)]) == 0
    out = capsys.readouterr().out
    assert out.startswith("ok   plain.xml (hand-written; from init, failures none, "
                          "disturbances none)")
    assert "[weaker than the domain asks: failures none < declared; disturbances none < " \
           "declared - the good-weather baseline]" in out


def test_unneeded_weakening_is_pointed_out(tmp_path, capsys):
    manifest = textwrap.dedent("""\
        domains: ../domains
        trees:
          - tree: robust.xml
            domain: two_rooms.yaml
            verify: {disturbances: none}
            weaker_because: "written before the tree was robust"
        """)
    generated = _gate(tmp_path, manifest=manifest)
    assert main(["generate", str(tmp_path / "domains" / "two_rooms.yaml"), "--method",
                 "backchain", "-o", str(generated / "robust.xml")]) == 0
    capsys.readouterr()
    assert main(["check", str(generated)]) == 0
    assert "(note: it converges under the domain's regime too; drop the weakening)" in \
        capsys.readouterr().out


def test_unreadable_hand_written_tree_is_bad_input(tmp_path, capsys):
    manifest = "domains: ../domains\ntrees:\n  - {tree: broken.xml, domain: two_rooms.yaml}\n"
    generated = _gate(tmp_path, manifest=manifest)
    (generated / "broken.xml").write_text('<root BTCPP_format="4">\n  <BehaviorTree ID="M">\n'
                                          '    <NoSuchNode/>\n  </BehaviorTree>\n</root>\n')
    capsys.readouterr()
    assert main(["check", str(generated)]) == 2
    out = capsys.readouterr().out
    assert "FAIL broken.xml (hand-written;" in out
    assert f"{generated / 'broken.xml'}:3:" in out


def test_stale_picture_fails(tmp_path, updated_gate, capsys):
    generated = _gate(tmp_path, updated_gate)
    picture = generated / "two_rooms.backchain.svg"
    picture.write_text(picture.read_text().replace("white", "pink", 1))
    capsys.readouterr()
    assert main(["check", str(generated)]) == 1
    assert "two_rooms.backchain.svg: differs from the checked-in tree's rendering" in \
        capsys.readouterr().out


def test_domain_without_a_tree_any_more_fails(tmp_path, updated_gate, capsys):
    generated = _gate(tmp_path, updated_gate)
    spec = tmp_path / "domains" / "two_rooms.yaml"
    spec.write_text(spec.read_text().replace("effects: [robot_at(to), not robot_at(from)]",
                                             "effects: [not robot_at(from)]"))
    capsys.readouterr()
    assert main(["check", str(generated)]) == 1
    out = capsys.readouterr().out
    assert "two_rooms.backchain.xml: no tree can be generated from its domain any more" in out


def test_missing_tree_file_fails(tmp_path, updated_gate, capsys):
    generated = _gate(tmp_path, updated_gate)
    (generated / "two_rooms.planner.xml").unlink()
    capsys.readouterr()
    assert main(["check", str(generated)]) == 1
    assert "FAIL two_rooms.planner.xml" in capsys.readouterr().out


@pytest.mark.parametrize("manifest, line, message", [
    ("trees:\n  - tree: a.xml\n    domain: two_rooms.yaml\n    colour: red\n", 4,
     "unknown key 'colour' in an entry of trees; allowed keys: tree, domain,"),
    ("trees:\n  - tree: a.xml\n", 2, "missing required key 'domain' in an entry of trees"),
    ("trees:\n  - tree: a.xml\n    domain: two_rooms.yaml\n    generate: {method: magic}\n", 4,
     "expected one of backchain, planner for generate: method, found 'magic'"),
    ("trees:\n  - tree: a.xml\n    domain: two_rooms.yaml\n    verify: {failures: some}\n", 4,
     "expected one of none, declared, any for verify: failures, found 'some'"),
    ("trees:\n  - tree: a.xml\n    domain: x.yaml\n    picture: a.png\n", 4,
     "expected an .svg file for picture"),
    ("trees:\n  - {tree: a.xml, domain: x.yaml}\n  - {tree: a.xml, domain: x.yaml}\n", 3,
     "'a.xml' is listed twice (first on line 2)"),
    ("trees: [\n", 2, "YAML syntax error"),
    ("trees: {a: 1}\n", 1, "expected a list for trees, found a mapping"),
    ("trees:\n  - {tree: '', domain: x.yaml}\n", 2, "expected a file name for tree, found ''"),
    ("trees:\n  - {tree: a.xml, domain: [a, b, c]}\n", 2,
     "expected a YAML spec or a PDDL domain and problem (1 or 2 paths) for domain, found 3"),
    ("trees:\n  - tree: a.xml\n    domain: x.yaml\n    generate: {method: planner, "
     "complete: yes}\n", 4, "expected one of true, false for generate: complete, found 'yes'"),
    ("trees:\n  - tree: a.xml\n    domain: x.yaml\n    verify: {start: all}\n", 4,
     "unknown key 'start' in verify; allowed keys: from, failures, disturbances"),
    ("trees: []\nreports:\n  - {report: r.md, domain: x.yaml, runs: 0}\n", 3,
     "expected a whole number of at least 1 for runs, found '0'"),
    ("trees: []\ncolour: red\n", 2, "unknown key 'colour' in the manifest"),
    ("", 1, "empty file: expected a mapping with a 'trees:' list"),
])
def test_bad_manifest_is_input_error_at_its_line(tmp_path, manifest, line, message):
    (tmp_path / "manifest.yaml").write_text(manifest)
    with pytest.raises(InputError) as error:
        gate.load_manifest(tmp_path)
    assert (error.value.file, error.value.line) == (str(tmp_path / "manifest.yaml"), line)
    assert error.value.message.startswith(message)


def test_no_manifest_exits_2(tmp_path, capsys):
    assert main(["check", str(tmp_path)]) == 2
    assert "expected a manifest manifest.yaml" in capsys.readouterr().err


def test_domain_paths_are_relative_to_the_domains_root(tmp_path):
    generated = _gate(tmp_path)
    manifest = gate.load_manifest(generated)
    assert manifest.domain_paths(("two_rooms.yaml",)) == \
        (str(generated / ".." / "domains" / "two_rooms.yaml"),)
    other = gate.load_manifest(generated, tmp_path / "domains")
    assert other.domains_root == tmp_path / "domains"


def test_unified_diff():
    assert gate.unified_diff("a\nb\n", "a\nb\n", "t.xml") == ""
    diff = gate.unified_diff("a\nb\n", "a\nc\n", "t.xml")
    assert diff.splitlines() == ["--- t.xml (checked in)", "+++ t.xml (regenerated)",
                                 "@@ -1,2 +1,2 @@", " a", "-b", "+c"]


def test_a_tree_past_the_explicit_limit_is_verified_symbolically(tmp_path, updated_gate):
    generated = _gate(tmp_path, updated_gate)
    manifest = gate.load_manifest(generated)
    entry = manifest.trees[0]
    task = ground(load_domain(list(manifest.domain_paths(entry.domain))))
    explicit = gate.check_tree(manifest, entry, task)
    assert explicit.ok and explicit.engine == "explicit"
    assert "verified symbolically" not in explicit.line()
    past = gate.check_tree(manifest, entry, task, max_configurations=2)
    assert past.ok and past.engine == "symbolic"
    assert past.figures == explicit.figures  # the same region of attraction, worst case
    assert past.line() == explicit.line().replace(
        f"{explicit.regime.describe()})", f"{explicit.regime.describe()}; verified symbolically)")
