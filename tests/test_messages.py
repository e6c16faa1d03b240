"""Library messages name settings in the library's own words, never a command-line option:
the command line translates them (`btsynth_cli.arguments.with_options`)."""

from __future__ import annotations

import ast
import re

from btsynth_cli.arguments import OPTIONS, with_options
from tests.support.catalogue import REPO

OPTION = re.compile(r"(?<![\w`-])--[a-z]")


def _docstrings(tree: ast.AST) -> set[int]:
    return {id(node.body[0].value) for node in ast.walk(tree)
            if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef)) and node.body
            and isinstance(node.body[0], ast.Expr) and isinstance(node.body[0].value, ast.Constant)}


def test_no_library_string_names_an_option():
    found = []
    for path in sorted((REPO / "src" / "btsynth").rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        docs = _docstrings(tree)
        found += [f"{path.name}:{node.lineno}: {node.value!r}" for node in ast.walk(tree)
                  if isinstance(node, ast.Constant) and isinstance(node.value, str)
                  and id(node) not in docs and OPTION.search(node.value)]
    assert found == []


def test_the_command_line_writes_settings_as_its_options():
    assert with_options("more than `max_nodes` 20") == "more than --max-nodes 20"
    assert with_options("`robust` with `method` planner needs `shape` rldc") == \
        "--robust with --method planner needs --shape rldc"
    assert with_options("see `btsynth check`") == "see `btsynth check`"  # not a setting
    assert all(flag == "--" + name.replace("_", "-") for name, flag in OPTIONS.items())


def test_a_setting_the_command_has_no_option_for_is_not_named_as_an_option():
    assert with_options("raise `max_configurations`, or start `from` init", "btsynth compare",
                        {"--from", "--runs"}) == (
        "raise the max configurations limit (not an option of `btsynth compare`), or start "
        "--from init")


def test_a_limit_met_inside_compare_names_no_option_compare_lacks(monkeypatch, capsys):
    from btsynth.app import compare
    from btsynth.errors import LimitReached
    from btsynth_cli.main import main
    from tests.support.catalogue import spec_path

    def hits_the_limit(*args, **kwargs):
        raise LimitReached("limit reached: more than 5 reachable world states (raise "
                           "`max_configurations`, or start `from` init)", "max_configurations")
    monkeypatch.setattr(compare, "compare", hits_the_limit)
    assert main(["compare", str(spec_path("two_rooms"))]) == 1
    err = capsys.readouterr().err
    assert "--max-configurations" not in err and "start --from init" in err, err
    assert "max configurations limit (not an option of `btsynth compare`)" in err, err


def test_out_of_memory_names_the_limits_of_the_command_only(monkeypatch, capsys):
    from btsynth.app import compare
    from btsynth_cli.main import main
    from tests.support.catalogue import spec_path

    def runs_out(*args, **kwargs):
        raise MemoryError
    monkeypatch.setattr(compare, "compare", runs_out)
    assert main(["compare", str(spec_path("two_rooms"))]) == 1
    assert capsys.readouterr().err == ("btsynth: limit reached: out of memory; lower the "
                                       "problem size\n")
