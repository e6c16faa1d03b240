"""A machine-readable output sent to standard output (`--json -`, `--markdown -`, `-o -`)
has standard output to itself: the text report goes to standard error, so that
`btsynth verify ... --json - | jq` reads one JSON document. Two outputs to `-` are refused
before any work."""

from __future__ import annotations

import json

import pytest

from btsynth_cli.main import main
from tests.support.catalogue import REPO, spec_path

TWO_ROOMS = spec_path("two_rooms")


def run_cli(capsys, *argv) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.fixture
def tree(tmp_path, capsys):
    path = tmp_path / "tree.xml"
    assert main(["generate", str(TWO_ROOMS), "-o", str(path)]) == 0
    capsys.readouterr()
    return path


def test_verify_json_to_stdout_is_one_json_document(tree, capsys):
    code, out, err = run_cli(capsys, "verify", TWO_ROOMS, tree, "--json", "-")
    assert code == 0, err
    assert json.loads(out)["verdict"] == "converges"
    assert err.startswith("verdict: converges")  # the text report, out of the JSON's way


def test_verify_json_to_a_file_keeps_the_text_on_stdout(tree, tmp_path, capsys):
    code, out, err = run_cli(capsys, "verify", TWO_ROOMS, tree, "--json",
                             tmp_path / "v.json")
    assert code == 0, err
    assert out.startswith("verdict: converges")
    assert json.loads((tmp_path / "v.json").read_text())["verdict"] == "converges"


def test_verify_refuses_two_outputs_to_stdout_before_any_work(tree, capsys):
    code, out, err = run_cli(capsys, "verify", TWO_ROOMS, tree, "--json", "-", "--graph", "-")
    assert code == 2 and out == ""
    assert "--json and --graph both write to standard output" in err, err


@pytest.mark.slow  # compare builds five trees, the planner's among them: over a second
def test_compare_json_to_stdout_is_one_json_document(capsys):
    code, out, err = run_cli(capsys, "compare", TWO_ROOMS, "--runs", "2", "--json", "-")
    assert code == 0, err
    assert json.loads(out)["domain"] == "two_rooms"
    assert "recommend" in err.lower(), err


@pytest.mark.slow
def test_compare_markdown_to_stdout_leaves_the_text_report_out(capsys):
    code, out, err = run_cli(capsys, "compare", TWO_ROOMS, "--runs", "2", "--markdown", "-")
    assert code == 0, err
    assert out.lstrip().startswith("#") and "recommend" in err.lower()


def test_compare_refuses_json_and_markdown_both_to_stdout(capsys):
    code, out, err = run_cli(capsys, "compare", TWO_ROOMS, "--runs", "2", "--json", "-",
                             "--markdown", "-")
    assert code == 2 and out == ""
    assert "both write to standard output" in err, err


def test_every_json_option_is_covered_here():
    """Commands with a --json option: each has a standard-output test above."""
    commands = sorted(p.stem.removeprefix("cmd_") for p in (REPO / "cli").glob("cmd_*.py")
                      if '"--json"' in p.read_text(encoding="utf-8"))
    assert commands == ["compare", "verify"]
