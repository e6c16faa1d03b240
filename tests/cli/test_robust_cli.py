"""`btsynth generate --robust`: exit codes, rounds on stderr, deterministic bytes, no partial
output, and the regime flags."""

from __future__ import annotations

import pytest

from btsynth.bt.xml import read_xml
from btsynth.task.regime import Regime
from btsynth.verify.verifier import verify
from btsynth_cli.main import main
from tests.support.catalogue import DOMAINS_DIR, load_task
from tests.support.spec_examples import FRAGILE, STRANDED

PICK_PLACE = str(DOMAINS_DIR / "pick_place.yaml")


@pytest.mark.parametrize("method", ("backchain", "planner"))
def test_generate_robust_exit_0_rounds_on_stderr_and_same_bytes(tmp_path, capsys, method):
    first, second = tmp_path / "a.xml", tmp_path / "b.xml"
    assert main(["generate", PICK_PLACE, "--method", method, "--robust", "-o", str(first)]) == 0
    err = capsys.readouterr().err
    assert "round 0: " in err and "robust: converges from init" in err
    assert main(["generate", PICK_PLACE, "--method", method, "--robust", "-o", str(second)]) == 0
    assert first.read_bytes() == second.read_bytes()
    task = load_task((DOMAINS_DIR / "pick_place.yaml",))
    assert verify(task, read_xml(first), Regime()).converges


def test_generate_robust_from_all(tmp_path, capsys):
    out = tmp_path / "tree.xml"
    assert main(["generate", PICK_PLACE, "--robust", "--from", "all", "-o", str(out)]) == 0
    err = capsys.readouterr().err
    assert "robust: converges from all" in err
    assert "always reaches the goal from 40 of 40 start states" in err
    task = load_task((DOMAINS_DIR / "pick_place.yaml",))
    assert verify(task, read_xml(out), Regime("all")).converges


def test_unrecoverable_states_are_reported_and_exit_0(tmp_path, capsys):
    spec = tmp_path / "fragile.yaml"
    spec.write_text(FRAGILE)
    assert main(["generate", str(spec), "--robust", "-o", str(tmp_path / "t.xml")]) == 0
    err = capsys.readouterr().err
    assert "unrecoverable state" in err and "not counted against the tree" in err


@pytest.mark.parametrize("method", ("backchain", "planner"))
def test_uncoverable_state_exit_1_names_it_and_leaves_no_file(tmp_path, capsys, method):
    spec, out = tmp_path / "stranded.yaml", tmp_path / "t.xml"
    spec.write_text(STRANDED)
    assert main(["generate", str(spec), "--method", method, "--robust", "-o", str(out)]) == 1
    err = capsys.readouterr().err
    assert "round 0: " in err and "stopped: no progress" in err and "(at_home): " in err
    assert "Traceback" not in err
    assert not out.exists()


def test_round_limit_exit_1(tmp_path, capsys):
    out = tmp_path / "t.xml"
    assert main(["generate", PICK_PLACE, "--robust", "--from", "all", "--max-rounds", "0",
                 "-o", str(out)]) == 1
    assert "limit reached" in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.parametrize("flags", (["--failures", "any"], ["--from", "all"],
                                   ["--disturbances", "none"], ["--max-rounds", "3"]))
def test_regime_flags_need_robust(tmp_path, capsys, flags):
    assert main(["generate", PICK_PLACE, *flags, "-o", str(tmp_path / "t.xml")]) == 2
    assert "applies to generate --robust" in capsys.readouterr().err


def test_robust_planner_refuses_other_shapes(tmp_path, capsys):
    assert main(["generate", PICK_PLACE, "--method", "planner", "--shape", "sequence",
                 "--robust", "-o", str(tmp_path / "t.xml")]) == 2
    assert "needs --shape rldc" in capsys.readouterr().err


def test_negative_max_rounds_is_bad_input(tmp_path, capsys):
    assert main(["generate", PICK_PLACE, "--robust", "--max-rounds", "-1",
                 "-o", str(tmp_path / "t.xml")]) == 2
    assert "--max-rounds must be 0 or more" in capsys.readouterr().err
