"""`btsynth generate` and the method table: output, errors and exit codes, contingencies."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from btsynth.bt.nodes import Status
from btsynth.bt.xml import read_xml_text
from btsynth.errors import InputError
from btsynth.registry import METHODS
from btsynth.sim.tick import compile_tree
from btsynth.synth.generate import Request, generate
from btsynth.synth.planner.method import synthesize_planner
from btsynth.task.regime import Regime
from btsynth.verify.verifier import verify
from btsynth_cli.main import main
from tests.support.catalogue import DOMAINS_DIR, load_task, pddl_pair, spec_path

PICK_PLACE = DOMAINS_DIR / "pick_place.yaml"
DECLARED = Regime("init", "declared", "declared")


def _generate(tmp_path: Path, *args: str) -> tuple[int, Path]:
    out = tmp_path / "tree.xml"
    code = main(["generate", *args, "-o", str(out)])
    return code, out


def test_method_table_lists_both_methods():
    assert sorted(METHODS) == ["backchain", "planner"]


def test_planner_cli_writes_the_tree_and_a_summary(tmp_path, capsys):
    code, out = _generate(tmp_path, str(PICK_PLACE), "--method", "planner")
    assert code == 0
    line = capsys.readouterr().out.strip()
    assert line.startswith("planner (fast-downward, rldc): ") and " nodes, depth " in line
    assert line.endswith(" s")
    tree = read_xml_text(out.read_text())
    assert tree.kind == "ReactiveSequence"  # contingencies to the left of the mission
    assert tree.children[0].meta_value("_contingency") == "recharge"


def test_output_is_byte_identical_across_runs(tmp_path):
    first = tmp_path / "a"
    second = tmp_path / "b"
    first.mkdir()
    second.mkdir()
    assert _generate(first, str(PICK_PLACE), "--method", "planner")[0] == 0
    assert _generate(second, str(PICK_PLACE), "--method", "planner")[0] == 0
    assert (first / "tree.xml").read_bytes() == (second / "tree.xml").read_bytes()


@pytest.mark.parametrize("shape", ["sequence", "parallel"])
def test_pddl_pair_with_pyperplan_and_other_shapes(tmp_path, shape):
    domain, problem = pddl_pair("blocksworld", "sussman")
    code, out = _generate(tmp_path, str(domain), str(problem), "--method", "planner",
                          "--planner", "pyperplan", "--shape", shape)
    assert code == 0
    task = load_task((domain, problem))
    verdict = verify(task, read_xml_text(out.read_text()), Regime("init", "none", "none"))
    assert verdict.verdict == "converges"


def test_missing_planner_exits_3_and_writes_nothing(tmp_path, capsys):
    code, out = _generate(tmp_path, str(PICK_PLACE), "--method", "planner", "--planner",
                          "no-such-planner")
    assert code == 3
    assert "no-such-planner" in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.parametrize("planner, text", [("fast-downward", "proved"),
                                           ("pyperplan", "found no plan")])
def test_unsolvable_spec_exits_1(tmp_path, capsys, planner, text):
    code, out = _generate(tmp_path, str(spec_path("unsolvable")), "--method", "planner",
                          "--planner", planner)
    assert code == 1
    assert text in capsys.readouterr().err
    assert not out.exists()


def test_output_equal_to_an_input_is_refused(tmp_path, capsys):
    spec = tmp_path / "spec.yaml"
    spec.write_text(PICK_PLACE.read_text())
    code = main(["generate", str(spec), "--method", "planner", "-o", str(spec)])
    assert code == 2
    assert spec.read_text() == PICK_PLACE.read_text()


@pytest.mark.parametrize("args", [["--method", "backchain", "--shape", "rldc"],
                                  ["--method", "backchain", "--planner", "pyperplan"],
                                  ["--method", "planner", "--shape", "parallel", "--complete"]])
def test_options_that_do_not_apply_exit_2(tmp_path, args):
    code, out = _generate(tmp_path, str(PICK_PLACE), *args)
    assert code == 2 and not out.exists()


def test_backchain_goes_through_the_table(tmp_path, capsys):
    code, out = _generate(tmp_path, str(spec_path("two_rooms")), "--method", "backchain")
    assert code == 0
    assert capsys.readouterr().out.startswith("backchain")


def test_request_with_an_unknown_method_is_bad_input():
    task = load_task((spec_path("two_rooms"),))
    with pytest.raises(InputError, match="method must be one of backchain, planner"):
        generate(task, Request(method="magic"))


@pytest.mark.slow
def test_complete_planner_tree_converges_under_declared_failures_and_disturbances():
    task = load_task((PICK_PLACE,))
    result = synthesize_planner(task, Request(method="planner", complete=True))
    details = dict(result.details)
    assert int(details["plans"]) > 1 and details["shape"] == "rldc"
    verdict = verify(task, result.tree, DECLARED)
    assert verdict.verdict == "converges", verdict.violations


def test_single_plan_tree_does_not_withstand_disturbances():
    """The plain RLDC of one plan has dead ends once the box is moved elsewhere."""
    task = load_task((PICK_PLACE,))
    result = synthesize_planner(task, Request(method="planner"))
    assert verify(task, result.tree, Regime("init", "none", "none")).verdict == "converges"
    assert verify(task, result.tree, DECLARED).verdict == "does_not_converge"


def test_contingency_recovery_runs_first_and_the_mission_continues():
    """The battery drains while the robot carries the box: recharge, then deliver."""
    task = load_task((PICK_PLACE,))
    tree = synthesize_planner(task, Request(method="planner")).tree
    exe = compile_tree(tree, task, "none")
    battery = task.bit(next(a for a in task.atoms if a.predicate == "battery_ok"))
    holding = task.bit(next(a for a in task.atoms if a.predicate == "holding"))
    world, memory, started, drained = task.initial, exe.initial_memory, [], False
    for _ in range(500):
        log: list = []
        status, world, memory = exe.tick(world, memory, lambda i, n: 0, log)
        started += [exe.actions[e[1]].skill.skill for e in log if e[0] == "start"]
        if status != Status.RUNNING:
            break
        if world & holding and not drained:
            world &= ~battery  # the disturbance battery_drains, scripted
            drained = True
    assert status == Status.SUCCESS and task.goal_holds(world)
    assert started[0] == "Pick" and "Charge" in started
    charge = started.index("Charge")
    assert started[charge - 1] == "MoveTo" and started[-1] == "Place"


def test_importing_the_method_draws_on_the_timeout(monkeypatch):
    """`timeout` counts from the call of `generate`: the time its method takes to import
    (unified-planning, for the planner method) is not given again to the method."""
    from btsynth import registry
    from btsynth.errors import NoTreeError
    from btsynth.synth.request import SPENT_TIMEOUT

    given = []

    def method(task, request):
        given.append(request.timeout)
        raise NoTreeError("stop after the call")

    def slow_load(table, name, option):
        time.sleep(0.05)
        return method

    task = load_task((spec_path("two_rooms"),))
    monkeypatch.setattr(registry, "load", slow_load)
    for timeout in (10.0, 0.01):
        with pytest.raises(NoTreeError):
            generate(task, Request(timeout=timeout))
    assert given[0] <= 10.0 - 0.05
    assert given[1] == SPENT_TIMEOUT  # spent: still positive, the method's limit to report
    with pytest.raises(NoTreeError):
        generate(task, Request())
    assert given[2] is None
