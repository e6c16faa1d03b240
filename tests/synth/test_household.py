"""The household domain at benchmark scale: its size, and the backward-chained trees of its
tasks (converge by the verifier, reach the goal in BehaviorTree.CPP, cost what an optimal
planner's plan costs). A fixed sample in the default run; every task under `-m slow`."""

from __future__ import annotations

import pytest

from btsynth.domain.load import load_domain
from btsynth.domain.tasks import select_task
from btsynth.synth.backchain import regression
from btsynth.synth.backchain.analysis import WorldAnalysis
from btsynth.synth.backchain.expander import synthesize
from btsynth.synth.backchain.reachability import Budget
from btsynth.synth.backchain.relevance import relevant_skills
from btsynth.task.ground import ground, retarget
from btsynth.task.regime import Regime
from btsynth.verify.verifier import verify
from tests.support.catalogue import HOUSEHOLD
from tests.support.optimal import optimal_cost
from tests.support.runs import nominal_run

DECLARED = Regime("init", "declared", "declared")
SAMPLE = (1, 12, 29, 45, 58)  # single goals (a container, dressing, cutting), two and three goals
# the costs of the sample's optimal plans (Fast Downward, A* with LM-cut; checked again by
# test_sample_costs_equal_the_optimal_planners under -m slow)
SAMPLE_OPTIMAL = {1: 14.0, 12: 73.0, 29: 45.0, 45: 81.0, 58: 91.0}


@pytest.fixture(scope="module")
def household():
    spec = load_domain([str(HOUSEHOLD)])
    world = ground(spec)
    return spec, world, WorldAnalysis(world)


def tree_of(household, number: int):
    spec, world, analysis = household
    task = retarget(world, select_task(spec, number))
    return task, synthesize(task, analysis=analysis)


def test_the_domain_has_benchmark_scale(household):
    spec, world, _ = household
    assert len(spec.objects) >= 40 and len(spec.skills) >= 50 and len(world.skills) >= 900
    names = {p.name for p in spec.predicates}
    assert {"holding_left", "holding_right", "left_free", "right_free", "open",
            "switched_on"} <= names
    assert len(spec.tasks) >= 100
    sizes = {len(t.goal) for t in spec.tasks}
    assert sizes == {1, 2, 3, 4}


def test_a_retargeted_world_keeps_what_was_learnt(household):
    spec, world, analysis = household
    task = retarget(world, select_task(spec, 2))
    assert analysis.serves(task) and analysis.serves(world)


def test_a_goal_its_relevant_skills_reach_never_needs_the_worlds_mutexes(household):
    spec, world, _ = household
    fresh = WorldAnalysis(world)
    for number in SAMPLE:
        synthesize(retarget(world, select_task(spec, number)), analysis=fresh)
    assert not fresh.knows_mutexes


@pytest.mark.parametrize("number", SAMPLE[1:])
def test_relevant_skills_mutexes_find_the_chain_the_worlds_find(household, number):
    # sound mutexes only prune conditions that are on no chain from the initial state: the
    # relevant skills' own h2 pairs give the same chain as the world's
    spec, world, analysis = household
    task = retarget(world, select_task(spec, number))
    relevant = relevant_skills(task, analysis)
    goal = regression.goal_condition(task)

    def chain(mutex):
        return regression.search(task, goal, mutex, Budget(50_000, None), start=task.initial,
                                 analysis=analysis, cheapest=True, skills=relevant)
    own = chain(analysis.chain_mutexes(relevant))
    assert own.covers_start and own == chain(analysis.mutexes)


@pytest.mark.parametrize("number", SAMPLE)
def test_sample_tree_converges_and_reaches_the_goal_in_btcpp(household, number):
    task, result = tree_of(household, number)
    assert verify(task, result.tree, DECLARED).converges
    outcome, cost = nominal_run("btcpp", result.tree, task)
    assert outcome == "success"
    assert nominal_run("ours", result.tree, task) == (outcome, cost)
    assert cost == float(dict(result.details)["nominal_cost"])
    assert cost == SAMPLE_OPTIMAL[number]


def _optimal_cost(spec) -> float:
    cost = optimal_cost(spec, "fast-downward-opt", 300.0)
    assert cost is not None, "the optimal planner found no plan"
    return cost


@pytest.mark.slow
@pytest.mark.parametrize("number", SAMPLE)
def test_sample_costs_equal_the_optimal_planners(household, number):
    spec, _, _ = household
    assert _optimal_cost(select_task(spec, number)) == SAMPLE_OPTIMAL[number]


@pytest.mark.slow
def test_every_task_converges_and_reaches_its_goal_in_btcpp(household):
    # the cost against the optimal planner is checked on the sample above; over all tasks it
    # is `python -m benchmarks.household`'s job (one optimal planner run per task is too slow
    # for CI)
    spec, _, _ = household
    for number in range(1, len(spec.tasks) + 1):
        task, result = tree_of(household, number)
        assert verify(task, result.tree, DECLARED).converges, number
        outcome, cost = nominal_run("btcpp", result.tree, task)
        assert outcome == "success", number
        assert cost == float(dict(result.details)["nominal_cost"]), number
