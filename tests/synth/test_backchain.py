"""Backward chaining: the trees it builds, that they work, and what it refuses."""

from __future__ import annotations

import subprocess
import sys
from functools import cache

import pytest

from btsynth.bt.nodes import Category, Node, Status
from btsynth.bt.xml import write_xml
from btsynth.domain.load import load_domain
from btsynth.errors import InputError, LimitReached, NoTreeError
from btsynth.synth.backchain.expander import synthesize
from btsynth.task.ground import ground
from btsynth.task.regime import Regime
from btsynth.verify.verifier import verify
from tests.support.catalogue import ALL_DOMAINS, REPO, domain_id, pddl_pair, spec_path

NONE = Regime("init", "none", "none")
DECLARED = Regime("init", "declared", "declared")


@cache
def task_of(paths: tuple[str, ...]):
    return ground(load_domain(list(paths)))


@cache
def synthesis_of(paths: tuple[str, ...]):
    return synthesize(task_of(paths))


def _paths(domain) -> tuple[str, ...]:
    return tuple(str(p) for p in domain)


def _children_named(node: Node, prefix: str) -> list[Node]:
    return [c for c in node.children if (c.name or "").startswith(prefix)]


def _the(nodes: list[Node]) -> Node:
    assert len(nodes) == 1, [n.name for n in nodes]
    return nodes[0]


def _achieve(node: Node, literal: str) -> Node:
    """The PPA for `literal` among node's children (a ReactiveFallback)."""
    found = _the([c for c in node.children if c.meta_value("_achieves") == literal])
    assert found.kind == "ReactiveFallback"
    return found


# ---------------------------------------------------------------- pick and place (Figure 10)

PICK_PLACE = (str(REPO / "domains" / "pick_place.yaml"),)


def test_pick_place_tree_has_the_shape_of_figure_10():
    result = synthesis_of(PICK_PLACE)
    assert dict(result.details)["tree"] == "ppa"
    root = result.tree
    # contingency to the left of the mission
    assert root.kind == "ReactiveSequence"
    assert [c.meta_value("_contingency") for c in root.children] == ["recharge", None]
    mission = root.children[-1]
    assert mission.meta_value("_achieves") == "object_at(box, goal)"
    assert mission.children[0].kind == "ObjectAt"  # postcondition checked first
    place = _the(_children_named(mission, "object_at(box, goal) by Place(box, goal)"))
    assert place.children[-1].kind == "Place"
    assert place.children[-1].ports == (("o", "box"), ("l", "goal"))
    # place needs holding and being at the goal, holding first (conflict resolved)
    subgoals = [c.meta_value("_achieves") for c in place.children if c.meta_value("_achieves")]
    assert subgoals == ["holding(box)", "robot_at(goal)"]
    # holding needs the pick, at the origin first (where the box is)
    holding = _achieve(place, "holding(box)")
    picks = [c.name for c in holding.children[1:]]
    assert picks[0] == "holding(box) by Pick(box, origin)"
    assert all("Pick(box, " in p for p in picks)
    assert "holding(box) by Pick(box, goal)" not in picks  # needs the goal it serves
    pick = holding.children[1]
    assert _achieve(pick, "robot_at(origin)").children[0].kind == "RobotAt"
    # the pick's declared failure is retried, the guards checked again each tick
    assert pick.children[-1].meta_value("_retry") == "Pick(box, origin)"
    # reaching the goal location is a PPA over MoveTo
    to_goal = _achieve(place, "robot_at(goal)")
    assert {c.children[-1].kind for c in to_goal.children[1:]} == {"MoveTo"}


def test_pick_place_converges_under_its_declared_regime():
    task = task_of(PICK_PLACE)
    result = synthesis_of(PICK_PLACE)
    assert dict(result.details)["robust"] == "yes"
    assert verify(task, result.tree, DECLARED).converges


def test_conflict_spec_is_resolved_by_raising_priority():
    paths = (str(spec_path("conflict")),)
    result = synthesize(task_of(paths))
    assert dict(result.details)["tree"] == "ppa"
    place = result.tree.children[1]
    assert [c.meta_value("_achieves") for c in place.children[:-1]] == \
        ["holding(box)", "robot_at(goal)"]
    assert verify(task_of(paths), result.tree, NONE).converges


# ---------------------------------------------------------------- Sussman, unsolvable

@pytest.mark.parametrize("paths", [(str(spec_path("sussman")),),
                                   tuple(str(p) for p in pddl_pair("blocksworld", "sussman"))],
                         ids=["yaml", "pddl"])
def test_sussman_anomaly_is_solved_by_regression(paths):
    task = task_of(paths)
    result = synthesize(task)
    details = dict(result.details)
    assert details["tree"].startswith("regression")
    assert details["atom_level"].startswith("gave up")
    assert verify(task, result.tree, NONE).converges


def test_sussman_root_succeeds_only_at_the_goal():
    paths = (str(spec_path("sussman")),)
    tree = synthesize(task_of(paths)).tree
    assert tree.kind == "ReactiveFallback"
    assert tree.children[0].name == "goal holds"
    assert tree.children[1].kind == "KeepRunningUntilFailure"


def test_unsolvable_spec_is_proven_unsolvable():
    with pytest.raises(NoTreeError, match=r"goal unreachable from the initial state \(proven\)"):
        synthesize(task_of((str(spec_path("unsolvable")),)))


def test_unsolvable_spec_exits_1_through_the_cli(tmp_path):
    out = tmp_path / "tree.xml"
    run = subprocess.run([sys.executable, "-m", "btsynth_cli", "generate",
                          str(spec_path("unsolvable")), "--method", "backchain", "-o", str(out)],
                         capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 1, run.stderr
    assert "goal unreachable from the initial state (proven)" in run.stderr
    assert "Traceback" not in run.stderr
    assert not out.exists()


def test_unreachable_goal_found_by_exhausted_regression(tmp_path):
    # every goal atom is relaxed-reachable and not static, yet the goal is unreachable:
    # the robot can go from a to b but never back, and the goal wants it at a after b.
    spec = tmp_path / "one_way.yaml"
    spec.write_text("""\
domain: one_way
types: [place]
objects:
  place: [a, b]
predicates:
  at: {p: place}
  visited_b: {}
skills:
  Go:
    parameters: {}
    preconditions: [at(a)]
    effects: [at(b), not at(a), visited_b]
initial: [at(a)]
goal: [at(a), visited_b]
""")
    with pytest.raises(NoTreeError, match=r"\(proven\)"):
        synthesize(task_of((str(spec),)))


def test_a_goal_that_holds_in_every_state_gets_a_tree_that_succeeds(tmp_path):
    # `not f0` where no skill ever adds f0: the goal literal is static and folded away
    spec = tmp_path / "static_goal.yaml"
    spec.write_text("""\
domain: static_goal
predicates:
  f0: {}
  g: {}
skills:
  a:
    preconditions: []
    effects: [g]
initial: []
goal: [not f0]
""")
    task = task_of((str(spec),))
    tree = synthesize(task).tree
    assert tree.kind == "AlwaysSuccess"
    assert verify(task, tree, Regime()).converges


def test_limits_are_reported_as_limits_not_proofs():
    paths = tuple(str(p) for p in pddl_pair("blocksworld", "four_blocks"))
    with pytest.raises(LimitReached, match="search limit reached"):
        synthesize(task_of(paths), max_nodes=5)
    with pytest.raises(LimitReached, match="search limit reached"):
        synthesize(task_of(paths), complete=True, max_nodes=50)


def test_bad_regime_is_an_input_error():
    with pytest.raises(InputError, match="failures must be one of"):
        synthesize(task_of(PICK_PLACE), failures="sometimes")


# ---------------------------------------------------------------- every shipped domain

@pytest.mark.parametrize("domain", ALL_DOMAINS, ids=domain_id)
def test_every_shipped_domain_converges_from_init(domain):
    paths = _paths(domain)
    task = task_of(paths)
    result = synthesis_of(paths)
    assert verify(task, result.tree, NONE).converges
    details = dict(result.details)
    if details["robust"] == "yes":
        regime = Regime("init", details["failures"], details["disturbances"])
        assert verify(task, result.tree, regime).converges


def _btcpp_run(task, tree, max_ticks: int = 500) -> tuple[Status, int]:
    from btsynth.sim.btcpp import BtcppEngine

    session = BtcppEngine(tree, task, NONE).session()
    world = task.initial
    for _ in range(max_ticks):
        status, world, _, _ = session.tick(world, lambda weights: 0)
        if status != Status.RUNNING:
            return status, world
    return Status.RUNNING, world


@pytest.mark.parametrize("domain", ALL_DOMAINS, ids=domain_id)
def test_every_shipped_domain_reaches_the_goal_in_behaviortree_cpp(domain):
    pytest.importorskip("behaviortreepy")
    paths = _paths(domain)
    task = task_of(paths)
    status, world = _btcpp_run(task, synthesis_of(paths).tree)
    assert status == Status.SUCCESS
    assert task.goal_holds(world)


@pytest.mark.parametrize("name", ["sussman", "conflict"])
def test_example_specs_reach_the_goal_in_behaviortree_cpp(name):
    pytest.importorskip("behaviortreepy")
    paths = (str(spec_path(name)),)
    task = task_of(paths)
    status, world = _btcpp_run(task, synthesize(task).tree)
    assert status == Status.SUCCESS and task.goal_holds(world)


# ---------------------------------------------------------------- complete trees

@pytest.mark.parametrize("paths", [(str(spec_path("sussman")),), PICK_PLACE,
                                   (str(spec_path("conflict")),)],
                         ids=["sussman", "pick_place", "conflict"])
def test_complete_tree_converges_from_every_reachable_state(paths):
    task = task_of(paths)
    result = synthesize(task, complete=True)
    assert dict(result.details)["tree"] == "regression (complete)"
    check = verify(task, result.tree, Regime("all", "none", "none"))
    assert check.converges


# ---------------------------------------------------------------- determinism and readability

def _xml_in_subprocess(paths: tuple[str, ...], seed: str) -> str:
    code = ("import sys; from btsynth.domain.load import load_domain; "
            "from btsynth.task.ground import ground; "
            "from btsynth.synth.backchain.expander import synthesize; "
            "from btsynth.bt.xml import write_xml; "
            "sys.stdout.write(write_xml(synthesize(ground(load_domain(sys.argv[1:]))).tree))")
    run = subprocess.run([sys.executable, "-c", code, *paths], capture_output=True, text=True,
                         env={"PYTHONHASHSEED": seed, "PATH": ""}, check=True)
    return run.stdout


@pytest.mark.parametrize("paths", [PICK_PLACE, (str(spec_path("sussman")),)],
                         ids=["pick_place", "sussman"])
def test_output_is_byte_identical_across_runs_and_hash_seeds(paths):
    here = write_xml(synthesize(task_of(paths)).tree)
    assert write_xml(synthesize(task_of(paths)).tree) == here
    assert _xml_in_subprocess(paths, "1") == here
    assert _xml_in_subprocess(paths, "4242") == here


def test_every_composite_node_is_named():
    for domain in ALL_DOMAINS:
        tree = synthesis_of(_paths(domain)).tree
        for node in tree.walk():
            if node.category in (Category.CONTROL, Category.DECORATOR):
                assert node.name, f"{domain_id(domain)}: unnamed {node.kind}"


def test_failures_any_retries_every_action_and_still_converges():
    task = task_of(PICK_PLACE)
    result = synthesize(task, failures="any")
    actions = [n for n in result.tree.walk() if n.category is Category.ACTION]
    retried = {n.meta_value("_retry") for n in result.tree.walk() if n.meta_value("_retry")}
    assert {a.name for a in actions} == retried
    assert verify(task, result.tree, Regime("init", "any", "declared")).converges
