"""`btsynth verify` and `btsynth simulate` from the command line: output, JSON, exit codes."""

from __future__ import annotations

import json

from btsynth_cli.main import main
from tests.support.catalogue import TREES_DIR, spec_path

TREES = TREES_DIR


def args(spec: str, tree: str, *rest: str) -> list[str]:
    return [str(spec_path(spec)), str(TREES / f"{tree}.xml"), *rest]


def test_verify_converges_exit_0_and_json(tmp_path, capsys):
    out = tmp_path / "result.json"
    assert main(["verify", *args("two_rooms", "two_rooms_rldc", "--json", str(out))]) == 0
    text = capsys.readouterr().out
    assert "verdict: converges" in text
    assert "start states from which the tree always reaches the goal: 1 of 1" in text
    data = json.loads(out.read_text())
    assert data["verdict"] == "converges" and data["counterexample"] == []
    assert data["regime"] == {"start": "init", "failures": "declared", "disturbances": "declared"}


def test_verify_counterexample_exit_1(tmp_path, capsys):
    out = tmp_path / "result.json"
    assert main(["verify", *args("conflict", "conflict_ppa", "--json", str(out))]) == 1
    text = capsys.readouterr().out
    assert "violation: livelock" in text and "MoveTo(goal, origin)" in text
    data = json.loads(out.read_text())
    assert data["verdict"] == "does_not_converge" and data["counterexample"]


def test_verify_flags_override_the_spec_regime(capsys):
    assert main(["verify", *args("two_rooms", "two_rooms_sequence", "--failures", "none",
                                 "--disturbances", "none")]) == 0
    assert main(["verify", *args("two_rooms", "two_rooms_sequence", "--from", "all")]) == 1
    assert " of 8 (region of attraction)" in capsys.readouterr().out


def test_verify_limit_exit_1_without_verdict(capsys):
    code = main(["verify", *args("two_rooms", "two_rooms_rldc", "--max-configurations", "2")])
    assert code == 1
    captured = capsys.readouterr()
    assert "search limit reached" in captured.err and "verdict" not in captured.out


def test_verify_bad_input_exit_2(tmp_path, capsys):
    assert main(["verify", str(spec_path("two_rooms"))]) == 2
    assert "TREE.xml" in capsys.readouterr().err
    bad = tmp_path / "bad.xml"
    bad.write_text('<root BTCPP_format="4"><BehaviorTree ID="M"><Nope/></BehaviorTree></root>')
    assert main(["verify", str(spec_path("two_rooms")), str(bad)]) == 2
    assert "bad.xml:1" in capsys.readouterr().err
    wrong_domain = main(["verify", *args("conflict", "two_rooms_rldc")])
    assert wrong_domain == 2


def test_simulate_trace_and_engines_agree(capsys):
    common = ["--runs", "3", "--seed", "5", "--trace", "--failure-probability", "0.4"]
    assert main(["simulate", *args("two_rooms", "two_rooms_rldc", *common)]) == 0
    ours = capsys.readouterr().out
    assert main(["simulate", *args("two_rooms", "two_rooms_rldc", *common,
                                   "--engine", "btcpp")]) == 0
    btcpp = capsys.readouterr().out
    assert "tick    1:" in ours and "success: 3 (100.0%)" in ours
    assert ours.replace("engine: ours", "engine: btcpp") == btcpp


def test_simulate_failed_runs_exit_1(capsys):
    assert main(["simulate", *args("conflict", "conflict_ppa", "--runs", "2",
                                   "--max-ticks", "30")]) == 1
    assert "timeout: 2" in capsys.readouterr().out


def test_simulate_bad_probability_exit_2(capsys):
    assert main(["simulate", *args("two_rooms", "two_rooms_rldc",
                                   "--failure-probability", "2")]) == 2
