"""The symbolic engine's counterexamples replay, its counts are exact beyond 2**63, and
`btsynth verify --engine` reports which engine ran."""

from __future__ import annotations

import json

import pytest

from btsynth.bt.nodes import Category, Node, control
from btsynth.bt.xml import read_xml
from btsynth.domain.load import load_domain
from btsynth.domain.model import Atom, Literal, ObjectDecl, Predicate, Skill, Spec
from btsynth.sim.montecarlo import make_engine
from btsynth.task.ground import GroundSkill, GroundTask, ground
from btsynth.task.regime import Regime
from btsynth.verify.symbolic.engine import verify_symbolic
from btsynth.verify.verifier import DEAD_END, FALSE_SUCCESS
from btsynth_cli.main import main
from tests.support.catalogue import REPO, TREES_DIR, spec_path
from tests.support.replays import replay_violation

CASES = [("two_rooms", "two_rooms_sequence", Regime("init", "none", "declared")),
         ("two_rooms", "two_rooms_sequence", Regime("all", "declared", "declared")),
         ("two_rooms", "two_rooms_parallel", Regime("all", "any", "declared")),
         ("conflict", "conflict_false_success", Regime("init", "none", "none")),
         ("conflict", "conflict_ppa", Regime("all", "none", "none")),
         ("conflict", "conflict_rldc", Regime("all", "any", "none"))]



@pytest.mark.parametrize("spec_name, tree_name, regime", CASES)
@pytest.mark.parametrize("engine_name", ["ours", "btcpp"])
def test_counterexamples_replay_to_the_same_violation(spec_name, tree_name, regime,
                                                      engine_name):
    task = ground(load_domain([str(spec_path(spec_name))]))
    tree = read_xml(str(TREES_DIR / f"{tree_name}.xml"))
    result = verify_symbolic(task, tree, regime)
    if not result.violations:
        pytest.skip("this tree converges under this regime")
    engine = make_engine(engine_name, tree, task, regime)
    for violation in result.violations:
        final = replay_violation(engine, task, regime, violation)[-1]
        if violation.kind not in (DEAD_END, FALSE_SUCCESS):  # livelock: never goal-SUCCESS
            assert not (final.status == "SUCCESS" and task.goal_holds(final.world_after))


def independent_atoms(n: int, duration: int = 1, goal_atoms: int | None = None
                      ) -> tuple[GroundTask, Node]:
    """n atoms, one skill that makes each true; the goal: the first `goal_atoms` of them
    (default: all); the tree checks each goal atom in turn and runs its skill."""
    k = n if goal_atoms is None else goal_atoms
    predicates = tuple(Predicate(f"f{i}", (), f"F{i}") for i in range(n))
    skills = tuple(Skill(f"a{i}", (), (), (), f"A{i}") for i in range(n))
    atoms = tuple(Atom(f"f{i}") for i in range(n))
    spec = Spec("independent", "independent", (), (ObjectDecl("o", "object"),), predicates,
                skills, (), tuple(Literal(a, True) for a in atoms[:k]))
    ground_skills = tuple(GroundSkill(f"a{i}", (), 0, 0, 1 << i, 0, duration)
                          for i in range(n))
    task = GroundTask(spec, atoms, frozenset(), 0, (1 << k) - 1, 0, ground_skills)
    tree = control("ReactiveSequence", *(
        control("Fallback", Node(f"F{i}", Category.CONDITION), Node(f"A{i}", Category.ACTION))
        for i in range(k)))
    return task, tree


def test_counts_beyond_two_to_the_63_are_exact():
    task, tree = independent_atoms(70, goal_atoms=1)  # every world a start; the goal: f0
    result = verify_symbolic(task, tree, Regime("all", "none", "none"))
    assert result.converges
    assert result.states_considered == result.world_states == 2 ** 70
    assert result.region_of_attraction == 2 ** 70
    assert result.configurations == 2 ** 70 + 2 ** 69  # a0 running wherever f0 is false
    assert result.worst_case_ticks == 2
    assert json.loads(json.dumps(result.to_json()))["region_of_attraction"] == 2 ** 70


@pytest.mark.slow
def test_counts_beyond_two_to_the_63_with_running_actions_are_exact():
    task, tree = independent_atoms(70)
    result = verify_symbolic(task, tree, Regime("all", "none", "none"))
    assert result.converges
    assert result.states_considered == 2 ** 70
    assert result.region_of_attraction == 2 ** 70
    assert result.world_states == 2 ** 70
    # fresh memory in every world, and A_i running wherever f0..f(i-1) hold and f_i not
    assert result.configurations == 2 ** 70 + sum(2 ** (69 - i) for i in range(70))
    assert result.worst_case_ticks == 70 + 1  # each completion starts the next action
    assert json.loads(json.dumps(result.to_json()))["region_of_attraction"] == 2 ** 70


def test_small_independent_domain_agrees_with_the_explicit_engine():
    from btsynth.verify.verifier import verify

    task, tree = independent_atoms(5)
    regime = Regime("all", "none", "none")
    symbolic, explicit = verify_symbolic(task, tree, regime), verify(task, tree, regime)
    assert (symbolic.configurations, symbolic.region_of_attraction) == \
        (explicit.configurations, explicit.region_of_attraction) == (32 + 31, 32)


@pytest.mark.parametrize("engine", ["explicit", "symbolic", "auto"])
def test_cli_reports_the_engine(engine, tmp_path, capsys):
    out = tmp_path / "result.json"
    code = main(["verify", str(REPO / "domains" / "doors.yaml"),
                 str(REPO / "generated" / "doors.backchain.xml"), "--from", "all",
                 "--engine", engine, "--json", str(out)])
    text = capsys.readouterr().out
    ran = "explicit" if engine == "auto" else engine
    assert f"engine: {ran}" in text
    data = json.loads(out.read_text())
    assert data["engine"] == ran
    assert data["verdict"] == "does_not_converge" and code == 1
    assert data["region_of_attraction"] == 162


def test_cli_auto_switches_to_symbolic_at_the_configuration_limit(capsys):
    code = main(["verify", str(REPO / "domains" / "doors.yaml"),
                 str(REPO / "generated" / "doors.backchain.xml"), "--from", "all",
                 "--engine", "auto", "--max-configurations", "100"])
    text = capsys.readouterr().out
    assert "engine: symbolic" in text and "162 of 216 (region of attraction)" in text
    assert code == 1
