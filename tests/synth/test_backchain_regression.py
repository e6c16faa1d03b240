"""Conjunction-level regression and the reachability facts it relies on, checked against a
plain breadth-first search over world states (tests/catalogue.py)."""

from __future__ import annotations

from functools import cache

import pytest

from btsynth.domain.load import load_domain
from btsynth.synth.backchain import regression
from btsynth.synth.backchain.literals import bits
from btsynth.synth.backchain.reachability import Budget, mutexes, relaxed_costs
from btsynth.task.ground import ground
from tests.support.catalogue import goal_reachable, pddl_pair, spec_path, world_states

SMALL = {
    "sussman": (str(spec_path("sussman")),),
    "conflict": (str(spec_path("conflict")),),
    "pick_place": (str(spec_path("conflict").parents[2] / "domains" / "pick_place.yaml"),),
    "four_blocks": tuple(str(p) for p in pddl_pair("blocksworld", "four_blocks")),
}


@cache
def task_of(name: str):
    return ground(load_domain(list(SMALL[name])))


@cache
def complete_steps(name: str):
    task = task_of(name)
    return regression.search(task, regression.goal_condition(task), mutexes(task),
                             Budget(1_000_000, None))


@pytest.mark.parametrize("name", sorted(SMALL))
def test_mutexes_never_exclude_a_reachable_pair(name):
    task = task_of(name)
    mutex = mutexes(task)
    for state in world_states(task, failures=True, disturbances=True):
        assert mutex.consistent(state, 0), task.describe(state)
        for p in bits(state):
            assert state & ~mutex.partners[p] == 0


def test_mutexes_find_the_blocksworld_invariants():
    task = task_of("sussman")
    mutex = mutexes(task)
    bit = {str(a): 1 << i for i, a in enumerate(task.atoms)}
    assert not mutex.consistent(bit["holding(a)"] | bit["hand_empty"], 0)
    assert not mutex.consistent(bit["on_block(a, b)"] | bit["on_block(a, c)"], 0)
    assert mutex.consistent(bit["on_block(a, b)"] | bit["on_block(b, c)"], 0)


def test_relaxed_costs_are_zero_for_true_atoms_and_finite_for_reachable_ones():
    task = task_of("sussman")
    costs = relaxed_costs(task, task.initial)
    reachable = 0
    for state in world_states(task, failures=False, disturbances=False):
        reachable |= state
    for i in range(len(task.atoms)):
        if task.initial >> i & 1:
            assert costs[i] == 0
        assert (costs[i] < float("inf")) == bool(reachable >> i & 1)


@pytest.mark.parametrize("name", ["sussman", "conflict", "pick_place"])
def test_every_step_is_sound_in_every_reachable_state(name):
    task = task_of(name)
    found = complete_steps(name)
    for state in world_states(task, failures=True, disturbances=True):
        for step in found.steps:
            if step.condition.holds(state):
                skill = task.skills[step.skill]
                assert skill.applicable(state)
                assert step.leads_to.holds(skill.apply(state))


@pytest.mark.parametrize("name", ["sussman", "conflict", "pick_place"])
def test_complete_regression_covers_exactly_the_recoverable_states(name):
    task = task_of(name)
    found = complete_steps(name)
    assert found.exhausted
    for state in world_states(task, failures=True, disturbances=True):
        covered = found.goal.holds(state) or regression.first_step(found.steps, state) is not None
        assert covered == goal_reachable(task, state), task.describe(state)


@pytest.mark.parametrize("name", ["sussman", "four_blocks"])
def test_steps_lead_left_are_cost_ordered_and_not_subsumed(name):
    found = complete_steps(name)
    seen = [found.goal]
    previous_cost = 0.0
    for step in found.steps:
        assert step.leads_to in seen  # each step leads to a condition checked to its left
        assert step.cost_to_goal >= previous_cost
        assert not any(c.within(step.condition) for c in seen)  # subsumption pruning
        previous_cost = step.cost_to_goal
        seen.append(step.condition)


def test_regress_refuses_a_skill_that_undoes_the_condition():
    task = task_of("sussman")
    bit = {str(a): i for i, a in enumerate(task.atoms)}
    goal = regression.goal_condition(task)
    for k, skill in enumerate(task.skills):
        result = regression.regress(task, goal, k)
        if skill.delete & goal.pos or not skill.add & goal.pos:
            assert result is None, skill.name
        else:
            assert result is not None
            assert result.pos & skill.pre_pos == skill.pre_pos
            assert result.pos & ~skill.add & goal.pos == goal.pos & ~skill.add
    stack = task.skills.index(next(s for s in task.skills if s.name == "Stack(a, b)"))
    regressed = regression.regress(task, goal, stack)
    assert regressed is not None
    assert regressed.pos >> bit["on_block(b, c)"] & 1  # c minus add(a) kept
    assert not regressed.pos >> bit["on_block(a, b)"] & 1  # what the skill adds is dropped


def test_chain_from_the_initial_state_reaches_the_goal():
    task = task_of("sussman")
    found = regression.search(task, regression.goal_condition(task), mutexes(task),
                              Budget(100_000, None), start=task.initial)
    assert found.covers_start
    state = task.initial
    for _ in range(len(found.steps) + 1):
        if task.goal_holds(state):
            break
        step = regression.first_step(found.steps, state)
        state = task.skills[step.skill].apply(state)
    assert task.goal_holds(state)
    assert len(found.steps) == 6  # the optimal Sussman plan has six moves
