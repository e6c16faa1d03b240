"""`check --update` never writes over what the manifest reads: its own file, a domain file, a
hand-written tree (by any path: `./`, `..`, a symbolic or hard link), and never lets two
entries write the same file. Refused when the manifest is read, before any work."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from btsynth.app import check as gate
from btsynth.errors import InputError
from btsynth_cli.main import main
from tests.support.catalogue import TREES_DIR, spec_path

HAND_TREE = TREES_DIR / "two_rooms_rldc.xml"


def _layout(root: Path, manifest: str) -> Path:
    """root/domains/two_rooms.yaml, root/generated/{manifest.yaml, hand.xml, links}."""
    domains = root / "domains"
    domains.mkdir(parents=True, exist_ok=True)
    shutil.copy(spec_path("two_rooms"), domains / "two_rooms.yaml")
    generated = root / "generated"
    generated.mkdir(exist_ok=True)
    (generated / "manifest.yaml").write_text(manifest)
    shutil.copy(HAND_TREE, generated / "hand.xml")
    (generated / "sub").mkdir(exist_ok=True)
    link = generated / "spec_link.xml"
    if not link.is_symlink():
        link.symlink_to(domains / "two_rooms.yaml")
    hard = generated / "hand_hard.xml"
    if not hard.exists():
        os.link(generated / "hand.xml", hard)
    return generated


def _snapshot(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file()}


def test_a_tree_that_is_the_domain_spec_is_refused_and_the_spec_kept(tmp_path, capsys):
    generated = _layout(tmp_path, "domains: ../domains\ntrees:\n"
                        "  - {tree: ../domains/two_rooms.yaml, domain: two_rooms.yaml,\n"
                        "     generate: {method: backchain}}\n")
    before = _snapshot(tmp_path)
    assert main(["check", str(generated), "--update"]) == 2
    err = capsys.readouterr().err
    assert f"{generated / 'manifest.yaml'}:3: generated tree" in err
    assert "also an input" in err and "Traceback" not in err
    assert _snapshot(tmp_path) == before


GENERATED = "domain: two_rooms.yaml, generate: {method: backchain}"


@pytest.mark.parametrize("entries, line, message", [
    (f"  - {{tree: spec_link.xml, {GENERATED}}}\n", 3,  # a symbolic link to the spec
     "generated tree 'spec_link.xml' is also an input (a domain file"),
    (f"  - {{tree: manifest.yaml, {GENERATED}}}\n", 3,
     "generated tree 'manifest.yaml' is also an input (the manifest"),
    ("  - {tree: hand.xml, domain: two_rooms.yaml}\n"  # a hard link to hand.xml
     "reports:\n  - {report: hand_hard.xml, domain: two_rooms.yaml}\n", 5,
     "report 'hand_hard.xml' is also an input (a hand-written tree"),
    (f"  - {{tree: hand_hard.xml, {GENERATED}}}\n"
     "  - {tree: hand.xml, domain: two_rooms.yaml}\n", 4,
     "'hand.xml' is listed twice (first on line 3 as 'hand_hard.xml', the same file)"),
])
def test_an_output_that_is_an_input_by_another_path_is_refused(tmp_path, entries, line,
                                                               message):
    generated = _layout(tmp_path, "domains: ../domains\ntrees:\n" + entries)
    before = _snapshot(tmp_path)
    with pytest.raises(InputError) as caught:
        gate.load_manifest(generated)
    assert caught.value.line == line and message in caught.value.message, caught.value
    assert _snapshot(tmp_path) == before


@pytest.mark.parametrize("entries, message", [
    ("  - {tree: a.xml, domain: two_rooms.yaml, generate: {method: backchain}}\n"
     "  - {tree: ./sub/../a.xml, domain: two_rooms.yaml, generate: {method: backchain}}\n",
     "'./sub/../a.xml' is listed twice (first on line 3 as 'a.xml', the same file)"),
    ("  - {tree: a.xml, domain: two_rooms.yaml, generate: {method: backchain},"
     " picture: p.svg}\n"
     "  - {tree: b.xml, domain: two_rooms.yaml, generate: {method: backchain},"
     " picture: ./p.svg}\n",
     "'./p.svg' is listed twice (first on line 3 as 'p.svg', the same file)"),
    ("  - {tree: a.xml, domain: two_rooms.yaml, generate: {method: backchain}}\n"
     "  - {tree: hand.xml, domain: two_rooms.yaml, picture: hand.xml.svg}\n"
     "reports:\n  - {report: ./a.xml, domain: two_rooms.yaml}\n",
     "'./a.xml' is listed twice (first on line 3 as 'a.xml', the same file)"),
    ("  - {tree: hand.xml, domain: two_rooms.yaml, picture: sub.svg}\n"
     "reports:\n  - {report: sub, domain: two_rooms.yaml}\n",
     "report 'sub': expected an output file, found a directory"),
    ("  - {tree: " + "t" * 300 + ".xml, domain: two_rooms.yaml, "
     "generate: {method: backchain}}\n",
     "file name too long"),
])
def test_outputs_that_collide_or_cannot_be_written_are_refused(tmp_path, entries, message):
    generated = _layout(tmp_path, "domains: ../domains\ntrees:\n" + entries)
    before = _snapshot(tmp_path)
    with pytest.raises(InputError) as caught:
        gate.load_manifest(generated)
    assert message in caught.value.message, caught.value.message
    assert caught.value.file == str(generated / "manifest.yaml")
    assert _snapshot(tmp_path) == before


# -- random manifests ----------------------------------------------------------------------

# names a manifest entry may give as its output: fresh files, the same file spelt another
# way, and every kind of input (the manifest, the spec, a hand-written tree, links to them)
OUTPUT_NAMES = ("a.xml", "./a.xml", "sub/../a.xml", "b.xml", "a.svg", "./a.svg", "r.md",
                "sub/r.md", "hand.xml", "./hand.xml", "hand_hard.xml", "spec_link.xml",
                "manifest.yaml", "../domains/two_rooms.yaml", "../generated/b.xml", "sub",
                "sub/../../domains/two_rooms.yaml")
SVG_NAMES = tuple(n for n in OUTPUT_NAMES if n.endswith(".svg")) + (
    "hand.svg", "../domains/x.svg")

tree_entries = st.lists(st.fixed_dictionaries(
    {"tree": st.sampled_from(OUTPUT_NAMES), "generate": st.booleans(),
     "picture": st.none() | st.sampled_from(SVG_NAMES)}), min_size=1, max_size=4)
report_entries = st.lists(st.sampled_from(OUTPUT_NAMES), max_size=2)


def _manifest_text(trees, reports) -> str:
    lines = ["domains: ../domains", "trees:"]
    for entry in trees:
        text = f"  - {{tree: '{entry['tree']}', domain: two_rooms.yaml"
        if entry["generate"]:
            text += ", generate: {method: backchain}"
        if entry["picture"]:
            text += f", picture: '{entry['picture']}'"
        lines.append(text + "}")
    if reports:
        lines.append("reports:")
        lines += [f"  - {{report: '{name}', domain: two_rooms.yaml, runs: 1}}"
                  for name in reports]
    return "\n".join(lines) + "\n"


def _identity(path: Path) -> tuple[int, int]:
    status = path.stat()
    return status.st_dev, status.st_ino


def _check_random_manifest(root: Path, trees, reports, monkeypatch) -> None:
    generated = _layout(root, _manifest_text(trees, reports))
    hand_written = {generated / e["tree"] for e in trees if not e["generate"]}
    inputs = [generated / "manifest.yaml", root / "domains" / "two_rooms.yaml",
              *(p for p in hand_written if p.is_file())]
    protected = {_identity(p): p.read_bytes() for p in inputs}
    before = _snapshot(root)
    written: list[tuple[int, int]] = []
    real_write = gate.write_atomic

    def spy(target, data, inputs=()):
        real_write(target, data, inputs)
        written.append(_identity(Path(target)))

    # the work itself is not under test here, only where its results go
    monkeypatch.setattr(gate, "write_atomic", spy)
    monkeypatch.setattr(gate, "regenerate_xml", lambda task, recipe: HAND_TREE.read_text())
    monkeypatch.setattr(gate, "compare", lambda task, options: None)
    monkeypatch.setattr(gate, "as_markdown", lambda report: "# report\n")
    try:
        manifest = gate.load_manifest(generated)
    except InputError:
        assert _snapshot(root) == before  # refused: nothing at all was written
        return
    try:
        gate.update(manifest)
    except InputError:
        pass  # e.g. a picture of a tree file that is not XML: refused at the read
    for identity, data in protected.items():
        path = next(p for p in inputs if _identity(p) == identity)
        assert path.read_bytes() == data, f"{path} was written"
    assert len(written) == len(set(written)), "two entries wrote the same file"
    assert not [p for p in root.rglob("*.tmp")]


@settings(max_examples=25, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(trees=tree_entries, reports=report_entries)
def test_random_manifests_never_write_an_input_nor_one_file_twice(tmp_path_factory, trees,
                                                                  reports, monkeypatch):
    _check_random_manifest(tmp_path_factory.mktemp("gate"), trees, reports, monkeypatch)


@pytest.mark.slow
@settings(max_examples=400, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(trees=tree_entries, reports=report_entries)
def test_random_manifests_never_write_an_input_many(tmp_path_factory, trees, reports,
                                                    monkeypatch):
    _check_random_manifest(tmp_path_factory.mktemp("gate"), trees, reports, monkeypatch)
