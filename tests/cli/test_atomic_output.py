"""Atomic output (docs/design.md §8): an interrupted write leaves the old file intact, an
output that is also an input is refused, and a failing command leaves no output file
behind."""

from __future__ import annotations

import errno
import os
import shutil

import pytest

from btsynth import io as btio
from btsynth.bt.xml import read_xml
from btsynth.errors import InputError
from btsynth.io import refuse_input_as_output, write_atomic
from btsynth_cli.main import main
from tests.support.catalogue import REPO, pddl_pair, spec_path

OLD = "old content\n" * 100
TREE = REPO / "tests" / "trees" / "two_rooms_rldc.xml"


def leftovers(directory) -> list[str]:
    return sorted(p.name for p in directory.iterdir() if p.name.endswith(".tmp"))


@pytest.fixture
def old_file(tmp_path):
    path = tmp_path / "out.xml"
    path.write_text(OLD)
    return path


# -- write_atomic ------------------------------------------------------------------------

def test_failing_rename_leaves_the_old_file_and_no_temporary(old_file, monkeypatch):
    def broken_replace(src, dst):
        raise OSError(errno.EIO, "input/output error")

    monkeypatch.setattr(btio.os, "replace", broken_replace)
    with pytest.raises(InputError, match="cannot write"):
        write_atomic(old_file, "new content")
    assert old_file.read_text() == OLD
    assert leftovers(old_file.parent) == []


def test_write_that_dies_half_way_leaves_the_old_file(old_file, monkeypatch):
    real_fdopen = os.fdopen

    class HalfWriter:
        def __init__(self, handle):
            self.handle = handle

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.handle.close()

        def write(self, data):
            self.handle.write(data[:len(data) // 2])
            self.handle.flush()
            raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(btio.os, "fdopen", lambda fd, mode: HalfWriter(real_fdopen(fd, mode)))
    with pytest.raises(InputError, match="No space left"):
        write_atomic(old_file, "x" * 10_000)
    assert old_file.read_text() == OLD
    assert leftovers(old_file.parent) == []


def test_interrupt_during_the_write_leaves_the_old_file(old_file, monkeypatch):
    def interrupted(fd):
        raise KeyboardInterrupt

    monkeypatch.setattr(btio.os, "fsync", interrupted)
    with pytest.raises(KeyboardInterrupt):
        write_atomic(old_file, "new content")
    assert old_file.read_text() == OLD
    assert leftovers(old_file.parent) == []


def test_existing_output_is_replaced_as_a_whole_and_keeps_its_mode(old_file):
    old_file.chmod(0o640)
    write_atomic(old_file, "new\n")
    assert old_file.read_text() == "new\n"
    assert old_file.stat().st_mode & 0o777 == 0o640
    assert leftovers(old_file.parent) == []


def test_new_output_gets_the_permissions_open_would_give(tmp_path):
    umask = os.umask(0o022)
    try:
        write_atomic(tmp_path / "fresh.xml", b"\x00bytes")
    finally:
        os.umask(umask)
    assert (tmp_path / "fresh.xml").read_bytes() == b"\x00bytes"
    assert (tmp_path / "fresh.xml").stat().st_mode & 0o777 == 0o644


def test_a_symbolic_link_output_stays_a_link(tmp_path, old_file):
    link = tmp_path / "link.xml"
    link.symlink_to(old_file)
    write_atomic(link, "through the link\n")
    assert link.is_symlink()
    assert old_file.read_text() == "through the link\n"


@pytest.mark.parametrize("how", ["same path", "symbolic link", "hard link"])
def test_an_input_as_output_is_refused_and_untouched(tmp_path, old_file, how):
    output = {"same path": lambda: old_file,
              "symbolic link": lambda: (tmp_path / "s.xml").symlink_to(old_file)
              or tmp_path / "s.xml",
              "hard link": lambda: os.link(old_file, tmp_path / "h.xml") or tmp_path / "h.xml",
              }[how]()
    with pytest.raises(InputError, match="also an input") as caught:
        write_atomic(output, "overwritten", inputs=(str(old_file),))
    assert caught.value.file == str(output)
    assert old_file.read_text() == OLD
    with pytest.raises(InputError, match="also an input"):
        refuse_input_as_output(output, (str(old_file),))


def test_missing_directory_and_directory_as_output_are_input_errors(tmp_path):
    with pytest.raises(InputError, match="does not exist"):
        write_atomic(tmp_path / "nowhere" / "t.xml", "x")
    with pytest.raises(InputError, match="directory"):
        write_atomic(tmp_path, "x")


# -- commands: an input as output -------------------------------------------------------

def run_cli(capsys, *argv) -> tuple[int, str]:
    code = main([str(a) for a in argv])
    return code, capsys.readouterr().err


def copy_of(path, tmp_path):
    target = tmp_path / path.name
    shutil.copy(path, target)
    return target


def test_generate_refuses_to_overwrite_its_spec(tmp_path, capsys):
    spec = copy_of(spec_path("two_rooms"), tmp_path)
    before = spec.read_bytes()
    code, err = run_cli(capsys, "generate", spec, "-o", spec)
    assert code == 2 and "also an input" in err and "Traceback" not in err
    assert spec.read_bytes() == before


def test_verify_refuses_json_over_its_tree_or_spec(tmp_path, capsys):
    spec, tree = copy_of(spec_path("two_rooms"), tmp_path), copy_of(TREE, tmp_path)
    before = (spec.read_bytes(), tree.read_bytes())
    for victim in (tree, spec):
        code, err = run_cli(capsys, "verify", spec, tree, "--json", victim)
        assert code == 2 and "also an input" in err, err
    assert (spec.read_bytes(), tree.read_bytes()) == before


def test_render_refuses_to_overwrite_its_tree(tmp_path, capsys):
    tree = tmp_path / "tree.svg"  # an XML tree under a picture's name
    shutil.copy(TREE, tree)
    before = tree.read_bytes()
    code, err = run_cli(capsys, "render", tree, "-o", tree)
    assert code == 2 and "also an input" in err, err
    assert tree.read_bytes() == before


def test_export_pddl_refuses_to_overwrite_its_pddl_files(tmp_path, capsys):
    domain, problem = pddl_pair("blocksworld", "sussman")
    shutil.copy(domain, tmp_path / "domain.pddl")
    shutil.copy(problem, tmp_path / "problem.pddl")
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    code, err = run_cli(capsys, "export-pddl", tmp_path / "domain.pddl",
                        tmp_path / "problem.pddl", "-o", tmp_path)
    assert code == 2 and "also an input" in err, err
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before


# -- commands: no partial output ----------------------------------------------------------

def test_generate_on_a_bad_spec_writes_nothing(tmp_path, capsys):
    spec = tmp_path / "bad.yaml"
    spec.write_text(spec_path("two_rooms").read_text().replace("skills:", "skills: [", 1))
    code, err = run_cli(capsys, "generate", spec, "-o", tmp_path / "out.xml")
    assert code == 2 and err.startswith(f"{spec}:")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml"]


@pytest.mark.parametrize("method", ["backchain", "planner"])
def test_generate_on_an_unsolvable_spec_writes_nothing(tmp_path, capsys, method):
    code, err = run_cli(capsys, "generate", spec_path("unsolvable"), "--method", method,
                        "-o", tmp_path / "out.xml")
    assert code == 1, err
    assert list(tmp_path.iterdir()) == []


def test_failing_generate_leaves_an_existing_output_as_it_was(tmp_path, capsys, old_file):
    code, _ = run_cli(capsys, "generate", spec_path("unsolvable"), "-o", old_file)
    assert code == 1
    assert old_file.read_text() == OLD
    assert leftovers(tmp_path) == []


def test_generate_replaces_an_existing_output_with_a_whole_tree(tmp_path, capsys, old_file):
    code, _ = run_cli(capsys, "generate", spec_path("two_rooms"), "-o", old_file)
    assert code == 0
    fresh = tmp_path / "fresh.xml"
    assert run_cli(capsys, "generate", spec_path("two_rooms"), "-o", fresh)[0] == 0
    assert old_file.read_bytes() == fresh.read_bytes()
    read_xml(old_file)  # a whole, readable tree
    assert leftovers(tmp_path) == []


def test_write_atomic_all_refuses_or_fails_before_replacing_anything(tmp_path, monkeypatch):
    first, second = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    first.write_text(OLD)
    second.write_text(OLD)
    with pytest.raises(InputError, match="also an input"):
        btio.write_atomic_all(((first, "new"), (second, "new")), inputs=(str(second),))
    real_fdopen, calls = os.fdopen, []

    def second_write_fails(fd, mode):
        calls.append(fd)
        if len(calls) == 2:
            os.close(fd)
            raise OSError(errno.ENOSPC, "No space left on device")
        return real_fdopen(fd, mode)

    monkeypatch.setattr(btio.os, "fdopen", second_write_fails)
    with pytest.raises(InputError, match="No space left"):
        btio.write_atomic_all(((first, "new"), (second, "new")))
    assert (first.read_text(), second.read_text()) == (OLD, OLD)
    assert leftovers(tmp_path) == []
    monkeypatch.setattr(btio.os, "fdopen", real_fdopen)
    btio.write_atomic_all(((first, "new 1"), (second, "new 2")))
    assert (first.read_text(), second.read_text()) == ("new 1", "new 2")
    assert leftovers(tmp_path) == []
