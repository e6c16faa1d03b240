"""`btsynth scaffold` and `btsynth run`, and the Groot2 replays of `run`, `simulate --btlog`
and `verify --btlog`, read back with a reader written from the documented .btlog format."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

import pytest

from btsynth.bt.xml import read_xml
from btsynth.sim.btcpp import btcpp_xml
from btsynth_cli.main import main
from tests.support.btlog import check_wellformed, read_btlog
from tests.support.catalogue import ALL_DOMAINS, DOMAINS_DIR, REPO, domain_id, spec_path

pytest.importorskip("behaviortreepy")

PICK_PLACE = str(DOMAINS_DIR / "pick_place.yaml")
PICK_PLACE_TREE = str(REPO / "generated" / "pick_place.backchain.xml")
FAST = ("--rate", "100000")


def leaf_names_in_order(tree_xml: str) -> list[str]:
    body = ET.fromstring(tree_xml).find("BehaviorTree")
    assert body is not None
    return [e.get("name", "") for e in body.iter() if len(e) == 0]


@pytest.mark.parametrize("paths", ALL_DOMAINS, ids=[domain_id(p) for p in ALL_DOMAINS])
def test_a_scaffold_bound_to_the_sim_hook_reaches_the_goal(tmp_path, capsys, paths):
    domain = [str(p) for p in paths]
    skills, tree = tmp_path / "my_skills.py", tmp_path / "tree.xml"
    assert main(["scaffold", *domain, "-o", str(skills)]) == 0
    assert main(["generate", *domain, "--method", "backchain", "-o", str(tree)]) == 0
    capsys.readouterr()
    code = main(["run", *domain, str(tree), "--skills", str(skills), *FAST])
    out, err = capsys.readouterr()
    assert code == 0, out + err
    assert "run: SUCCESS after" in out and "the goal holds" in out
    assert "spec drift: none" in out
    assert err == ""


def test_scaffold_is_deterministic_and_documents_each_skill(tmp_path, capsys):
    first, second = tmp_path / "a.py", tmp_path / "b.py"
    assert main(["scaffold", PICK_PLACE, "-o", str(first)]) == 0
    assert main(["scaffold", PICK_PLACE, "-o", str(second)]) == 0
    text = first.read_text()
    assert text == second.read_text().replace(str(second), str(first))
    assert "class MoveTo:" in text and "def start(self, from_, to):" in text
    assert "preconditions: robot_at(from), path(from, to)" in text
    assert "effects: robot_at(to), not robot_at(from)" in text
    assert "def object_at(o, l):" in text
    assert "rclpy" in text


def test_scaffold_refuses_to_overwrite_its_input(capsys):
    assert main(["scaffold", PICK_PLACE, "-o", PICK_PLACE]) == 2
    assert "is also an input" in capsys.readouterr().err


# ------------------------------------------------------------------ run, its errors


def scaffold_with(tmp_path, extra: str) -> str:
    path = tmp_path / "my_skills.py"
    assert main(["scaffold", PICK_PLACE, "-o", str(path)]) == 0
    path.write_text(path.read_text() + extra)
    return str(path)


FORGETS_PLACE = """

class Place(Place):
    def running(self, o, l):  # reports success but never puts the box down
        return SUCCESS
"""


def test_run_reports_drift_as_json_lines(tmp_path, capsys):
    skills = scaffold_with(tmp_path, FORGETS_PLACE)
    drift_log = tmp_path / "drift.jsonl"
    code = main(["run", PICK_PLACE, PICK_PLACE_TREE, "--skills", skills, *FAST,
                 "--max-ticks", "20", "--drift-log", str(drift_log)])
    out, err = capsys.readouterr()
    assert code == 1
    lines = [json.loads(line) for line in drift_log.read_text().splitlines()]
    assert {"tick": 7, "drift": "effect_not_observed", "skill": "Place(box, goal)",
            "atom": "object_at(box, goal)", "expected": True, "observed": False} in lines
    assert f"spec drift: {len(lines)}" in out
    assert "Place(box, goal) returned SUCCESS but object_at(box, goal) is not observed" in out
    assert err == ""


def test_run_drift_goes_to_stderr_without_a_drift_log(tmp_path, capsys):
    skills = scaffold_with(tmp_path, FORGETS_PLACE)
    assert main(["run", PICK_PLACE, PICK_PLACE_TREE, "--skills", skills, *FAST,
                 "--max-ticks", "10"]) == 1
    err = capsys.readouterr().err
    assert [json.loads(line)["drift"] for line in err.splitlines()][0] == "effect_not_observed"


def test_run_sim_has_no_drift(capsys):
    assert main(["run", PICK_PLACE, PICK_PLACE_TREE, "--skills", "sim", *FAST]) == 0
    out, err = capsys.readouterr()
    assert "spec drift: none" in out and err == ""


@pytest.mark.parametrize("extra, code, message", [
    ("\ndel Pick\n", 2, "my_skills.py: skill Pick: expected a class Pick"),
    ("\nclass Pick(Pick):\n    def start(self, o):\n        return RUNNING\n", 2,
     "skill Pick: Pick.start(self, o) does not take (self, o, l) as the spec says"),
    ("\nclass Pick(Pick):\n    def running(self, o, l):\n        raise OSError('gripper')\n",
     1, "btsynth: tick 2: skill Pick(box, origin): running() raised OSError: gripper"),
])
def test_run_bad_skills_module(tmp_path, capsys, extra, code, message):
    skills = scaffold_with(tmp_path, extra)
    btlog = tmp_path / "run.btlog"
    capsys.readouterr()
    assert main(["run", PICK_PLACE, PICK_PLACE_TREE, "--skills", skills, *FAST,
                 "--btlog", str(btlog)]) == code
    out, err = capsys.readouterr()
    assert message in err
    assert "Traceback" not in err
    if code == 2:
        assert out == "" and not btlog.exists()  # refused before the first tick
    else:
        check_wellformed(read_btlog(btlog), btcpp_xml(read_xml(PICK_PLACE_TREE))[0])


def test_run_tick_limit_exit_1(capsys):
    assert main(["run", PICK_PLACE, PICK_PLACE_TREE, "--skills", "sim", *FAST,
                 "--max-ticks", "3"]) == 1
    assert "still RUNNING after 3 tick(s)" in capsys.readouterr().out


def test_run_bad_rate_is_a_usage_error(capsys):
    assert main(["run", PICK_PLACE, PICK_PLACE_TREE, "--skills", "sim", "--rate", "0"]) == 2


# ------------------------------------------------------------------ Groot2 replays


def test_run_btlog_is_a_groot2_replay_of_the_tree_run(tmp_path, capsys):
    btlog = tmp_path / "run.btlog"
    assert main(["run", PICK_PLACE, PICK_PLACE_TREE, "--skills", "sim", *FAST,
                 "--btlog", str(btlog)]) == 0
    log = read_btlog(btlog)
    run_xml = btcpp_xml(read_xml(PICK_PLACE_TREE))[0]
    check_wellformed(log, run_xml)
    assert leaf_names_in_order(log.xml) == leaf_names_in_order(
        open(PICK_PLACE_TREE).read())
    assert log.statuses_of(log.root_uid()) == ["RUNNING", "SUCCESS", "IDLE"]


def test_simulate_btlog_replays_the_first_failed_run(tmp_path, capsys):
    tree = str(REPO / "tests" / "trees" / "two_rooms_sequence.xml")
    spec = str(spec_path("two_rooms"))
    btlog = tmp_path / "sim.btlog"
    code = main(["simulate", spec, tree, "--runs", "30", "--seed", "3", "--trace",
                 "--failure-probability", "0.5", "--btlog", str(btlog)])
    out = capsys.readouterr().out
    assert code == 1
    line = next(x for x in out.splitlines() if x.startswith("Groot2 replay: run "))
    index = int(line.split()[3])
    block = out.split(f"run {index}: ")[1].split("\nrun ")[0]
    statuses = [row.split(":")[1].split()[0] for row in block.splitlines()
                if row.strip().startswith("tick ")]
    log = read_btlog(btlog)
    check_wellformed(log, btcpp_xml(read_xml(tree))[0])
    assert [s for s in log.statuses_of(log.root_uid()) if s != "IDLE"] == _collapse(statuses)
    assert statuses[-1] == "FAILURE"


def _collapse(statuses: list[str]) -> list[str]:
    """The root's transitions over ticks ending in `statuses`: BehaviorTree.CPP logs status
    changes only, and its control nodes turn RUNNING as a tick enters them."""
    out: list[str] = []
    for status in ["RUNNING", *statuses]:
        if not out or out[-1] != status:
            out.append(status)
    return out


CEX_CASES = [("two_rooms", "two_rooms_sequence", ("--disturbances", "none")),
             ("conflict", "conflict_false_success", ("--failures", "none", "--disturbances",
                                                     "none")),
             ("conflict", "conflict_rldc", ("--from", "all", "--failures", "any",
                                            "--disturbances", "none"))]


@pytest.mark.parametrize("spec, tree, flags", CEX_CASES)
def test_verify_btlog_root_statuses_are_the_counterexamples(tmp_path, capsys, spec, tree,
                                                            flags):
    tree_path = str(REPO / "tests" / "trees" / f"{tree}.xml")
    btlog, result = tmp_path / "cex.btlog", tmp_path / "result.json"
    code = main(["verify", str(spec_path(spec)), tree_path, *flags, "--json", str(result),
                 "--btlog", str(btlog)])
    assert code == 1
    counterexample = json.loads(result.read_text())["counterexample"]
    ticks = [step["status"] for step in counterexample if step["event"] == "tick"]
    log = read_btlog(btlog)
    check_wellformed(log, btcpp_xml(read_xml(tree_path))[0])
    root = log.statuses_of(log.root_uid())
    assert root[-1] == "IDLE"  # completed, or halted at the end of the replay
    assert [s for s in root if s != "IDLE"] == _collapse(ticks)
    assert "Groot2 replay: the counterexample re-enacted" in capsys.readouterr().out


def test_verify_btlog_without_counterexample_writes_nothing(tmp_path, capsys):
    btlog = tmp_path / "cex.btlog"
    assert main(["verify", PICK_PLACE, PICK_PLACE_TREE, "--btlog", str(btlog)]) == 0
    assert not btlog.exists()
    assert "no counterexample to record" in capsys.readouterr().out
