"""`run`'s runtime: BehaviorTree.CPP ticking a tree whose leaves call a skills binding, and the
monitor that reports where the world the conditions see drifts from the spec."""

from __future__ import annotations

import pytest

from btsynth.bt.xml import read_xml
from btsynth.domain.load import load_domain
from btsynth.domain.model import Atom
from btsynth.errors import InputError, SkillError
from btsynth.sim.btcpp import btcpp_xml
from btsynth.sim.runtime import (
    EFFECT_NOT_OBSERVED,
    PRECONDITION_LOST,
    RunOptions,
    needed,
    run_tree,
)
from btsynth.sim.skills import (
    RUNNING,
    SUCCESS,
    Binding,
    SimWorld,
    load_module,
    module_binding,
    sim_binding,
)
from btsynth.task.ground import ground
from tests.support.btlog import check_wellformed, read_btlog
from tests.support.catalogue import DOMAINS_DIR, REPO

pytest.importorskip("behaviortreepy")

DOMAIN = DOMAINS_DIR / "pick_place.yaml"
TREE = REPO / "generated" / "pick_place.backchain.xml"
FAST = RunOptions(rate=100_000.0, max_ticks=200)


def pick_place():
    task = ground(load_domain([str(DOMAIN)]))
    return task, read_xml(str(TREE))


def with_skill(binding: Binding, name: str, make) -> Binding:
    """`binding` with skill `name` replaced by `make(original_class)`."""
    def skill(spec_skill):
        original = binding.skill(spec_skill)
        return make(original) if spec_skill.name == name else original
    return Binding(binding.origin, binding.condition, skill)


def test_sim_binding_reaches_the_goal_without_drift():
    task, tree = pick_place()
    world = SimWorld(task)
    outcome = run_tree(tree, task, sim_binding(world), FAST)
    assert (outcome.status, outcome.goal_observed, outcome.interrupted) == \
        ("SUCCESS", True, False)
    assert outcome.drifts == ()
    assert task.goal_holds(world.state)
    assert outcome.ticks == 7  # Pick 2 ticks + MoveTo 3 + Place 1, completions overlapping


def test_a_skill_that_forgets_its_effect_is_reported_as_drift():
    task, tree = pick_place()
    drifts = []

    def forgetful(original):
        class Place(original):
            def running(self, o, where):  # claims success, changes nothing
                return SUCCESS
        return Place

    binding = with_skill(sim_binding(SimWorld(task)), "Place", forgetful)
    outcome = run_tree(tree, task, binding, RunOptions(rate=100_000.0, max_ticks=30),
                       on_drift=drifts.append)
    assert outcome.drifts == tuple(drifts)
    lost = {(d.kind, d.skill, d.atom, d.expected) for d in outcome.drifts}
    assert (EFFECT_NOT_OBSERVED, "Place(box, goal)", "object_at(box, goal)", True) in lost
    assert (EFFECT_NOT_OBSERVED, "Place(box, goal)", "holding(box)", False) in lost
    assert all(d.kind == EFFECT_NOT_OBSERVED for d in outcome.drifts)
    assert not outcome.goal_observed


def test_a_running_skill_whose_precondition_is_lost_is_reported_once():
    task, tree = pick_place()
    world = SimWorld(task)
    carried_off = task.bit(Atom("robot_at", ("origin",)))

    def teleported(original):
        class MoveTo(original):
            def running(self, from_, to):  # the robot is carried off its start place
                world.state &= ~carried_off
                return RUNNING
        return MoveTo

    binding = with_skill(sim_binding(world), "MoveTo", teleported)
    # after Pick, the tree starts MoveTo(origin, goal), which then loses robot_at(origin)
    outcome = run_tree(tree, task, binding, RunOptions(rate=100_000.0, max_ticks=12))
    lost = [d for d in outcome.drifts if d.kind == PRECONDITION_LOST]
    assert [(d.skill, d.atom, d.expected) for d in lost] == \
        [("MoveTo(origin, goal)", "robot_at(origin)", True)]


def test_a_skill_that_raises_stops_the_run_with_the_tick_and_skill():
    task, tree = pick_place()

    def failing(original):
        class MoveTo(original):
            def running(self, from_, to):
                raise ConnectionError("navigation server went away")
        return MoveTo

    binding = with_skill(sim_binding(SimWorld(task)), "MoveTo", failing)
    with pytest.raises(SkillError) as caught:
        run_tree(tree, task, binding, FAST)
    assert str(caught.value) == ("tick 4: skill MoveTo(origin, goal): running() raised "
                                 "ConnectionError: navigation server went away")


def test_a_predicate_that_raises_stops_the_run_and_running_skills_are_halted():
    task, tree = pick_place()
    base = sim_binding(SimWorld(task))
    moving, halted = [], []

    def condition(predicate):
        function = base.condition(predicate)
        if predicate.name != "battery_ok":
            return function

        def battery_ok():
            if moving:
                raise TimeoutError("battery monitor silent")
            return function()
        return battery_ok

    def watched(original):
        class MoveTo(original):
            def start(self, from_, to):
                moving.append(True)
                return super().start(from_, to)

            def halt(self, from_, to):
                halted.append((from_, to))
                super().halt(from_, to)
        return MoveTo

    binding = with_skill(Binding(base.origin, condition, base.skill), "MoveTo", watched)
    with pytest.raises(SkillError, match=r"^tick 4: predicate battery_ok raised TimeoutError"):
        run_tree(tree, task, binding, FAST)
    assert halted == [("origin", "goal")]


def test_a_status_that_is_not_one_is_refused():
    task, tree = pick_place()

    def lazy(original):
        class Pick(original):
            def start(self, o, where):
                return "DONE"
        return Pick

    binding = with_skill(sim_binding(SimWorld(task)), "Pick", lazy)
    with pytest.raises(SkillError, match=r"tick 1: skill Pick\(box, origin\): start\(\) "
                                         r"returned 'DONE'; expected one of RUNNING"):
        run_tree(tree, task, binding, FAST)


def test_the_run_is_recorded_as_a_groot2_replay(tmp_path):
    task, tree = pick_place()
    path = tmp_path / "run.btlog"
    options = RunOptions(rate=100_000.0, max_ticks=200, btlog=str(path))
    outcome = run_tree(tree, task, sim_binding(SimWorld(task)), options)
    log = read_btlog(path)
    check_wellformed(log, btcpp_xml(tree)[0])
    root = log.statuses_of(log.root_uid())
    assert root == ["RUNNING", outcome.status, "IDLE"]
    assert list(tmp_path.iterdir()) == [path]


def test_a_stopped_run_halts_the_tree_and_completes_the_replay(tmp_path):
    task, tree = pick_place()
    path = tmp_path / "run.btlog"
    # stop after the 2nd tick, while Pick is RUNNING
    calls = iter(range(100))
    outcome = run_tree(tree, task, sim_binding(SimWorld(task)),
                       RunOptions(rate=100_000.0, btlog=str(path)),
                       stop=lambda: next(calls) >= 2)
    assert outcome.interrupted and outcome.status == "RUNNING"
    log = read_btlog(path)
    check_wellformed(log, btcpp_xml(tree)[0])
    nodes = log.nodes()
    pick = next(uid for uid, e in nodes.items() if e.get("name") == "Pick(box, origin)")
    assert log.statuses_of(pick) == ["RUNNING", "IDLE"]  # halted
    assert log.transitions[-1].uid == log.root_uid()
    assert log.transitions[-1].status == "IDLE"


# ------------------------------------------------------------------ skills modules


def write_module(tmp_path, text: str):
    path = tmp_path / "skills.py"
    path.write_text(text)
    return str(path)


def bind(tmp_path, text: str):
    task, tree = pick_place()
    path = write_module(tmp_path, text)
    predicates, skills = needed(task, tree)
    return module_binding(load_module(path), path, task.spec, SimWorld(task), predicates,
                          skills)


PREDICATES = """
sim = None
def robot_at(l): return sim.holds("robot_at", l)
def object_at(o, l): return sim.holds("object_at", o, l)
def holding(o): return sim.holds("holding", o)
def hand_empty(): return sim.holds("hand_empty")
def battery_ok(): return sim.holds("battery_ok")
"""


def skill_class(name: str, params: str) -> str:
    args = f", {params}" if params else ""
    return (f"\nclass {name}:\n"
            f"    def start(self{args}): return sim.start(self, '{name}'{args})\n"
            f"    def running(self{args}): return sim.running(self, '{name}'{args})\n"
            f"    def halt(self{args}): sim.halt(self, '{name}'{args})\n")


ALL_SKILLS = (skill_class("MoveTo", "a, b") + skill_class("Pick", "o, l") +
              skill_class("Place", "o, l") + skill_class("Charge", ""))


def test_a_complete_module_with_the_sim_hook_reaches_the_goal(tmp_path):
    task, tree = pick_place()
    binding = bind(tmp_path, PREDICATES + ALL_SKILLS)
    outcome = run_tree(tree, task, binding, FAST)
    assert (outcome.status, outcome.goal_observed, outcome.drifts) == ("SUCCESS", True, ())


@pytest.mark.parametrize("text, message", [
    (PREDICATES + skill_class("MoveTo", "a, b") + skill_class("Pick", "o, l"),
     "skill Place: expected a class Place with start/running/halt(o, l), found nothing"),
    (PREDICATES.replace("def holding(o)", "def holding(o, extra)") + ALL_SKILLS,
     "predicate holding: holding(o, extra) does not take (o) as the spec says"),
    (PREDICATES + ALL_SKILLS.replace("def running(self, o, l)", "def running(self, o)", 1),
     "skill Pick: Pick.running(self, o) does not take (self, o, l) as the spec says"),
    (PREDICATES + ALL_SKILLS.replace("    def halt(self): sim.halt(self, 'Charge')\n", ""),
     "skill Charge: class Charge has no method halt()"),
    (PREDICATES + ALL_SKILLS + "\nraise RuntimeError('no robot found')\n",
     "importing the skills module raised RuntimeError: no robot found"),
    ("def broken(:\n", "syntax error"),
])
def test_a_bad_module_is_refused_before_the_first_tick(tmp_path, text, message):
    with pytest.raises(InputError) as caught:
        bind(tmp_path, text)
    assert message in str(caught.value)
    assert str(caught.value).startswith(str(tmp_path / "skills.py"))


def test_a_constructor_that_raises_is_refused_before_the_first_tick(tmp_path):
    task, tree = pick_place()
    text = PREDICATES + ALL_SKILLS.replace(
        "class Pick:", "class Pick:\n    def __init__(self): raise OSError('no gripper')")
    with pytest.raises(InputError, match=r"skill Pick: Pick\(\) raised OSError: no gripper"):
        run_tree(tree, task, bind(tmp_path, text), FAST)


@pytest.mark.parametrize("seed", [0, 1, 2, 3, 4, 5])
def test_the_symbolic_world_runs_as_simulate_does_for_the_same_seed(seed):
    from btsynth.sim.montecarlo import make_engine, simulate
    from btsynth.sim.outcomes import Probabilities
    from btsynth.task.regime import Regime

    task, tree = pick_place()
    regime = Regime("init", "declared", "declared")
    probabilities = Probabilities(0.3, 0.2)
    report = simulate(make_engine("btcpp", tree, task, regime, probabilities), task, regime,
                      runs=1, seed=seed, probabilities=probabilities, max_ticks=200)
    expected = report.runs[0]
    world = SimWorld(task, regime, seed, probabilities)
    outcome = run_tree(tree, task, sim_binding(world), FAST)
    assert outcome.ticks == expected.ticks
    assert world.state == expected.final_world
    assert outcome.status == ("FAILURE" if expected.outcome == "failed" else "SUCCESS")
