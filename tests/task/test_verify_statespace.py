"""World-state facts the verifier relies on, against the catalogue's plain brute force."""

from __future__ import annotations

import pytest

from btsynth.domain.load import load_domain
from btsynth.errors import LimitReached
from btsynth.task.ground import ground
from btsynth.task.statespace import Recoverability, reachable_states, state_space
from tests.support.catalogue import EXAMPLE_SPECS, recoverable_states, spec_path, world_states


def task_of(name: str):
    return ground(load_domain([str(spec_path(name))]))


@pytest.mark.parametrize("name", EXAMPLE_SPECS)
def test_reachable_states_match_brute_force(name):
    task = task_of(name)
    assert set(reachable_states(task, "declared", True)) == world_states(task)
    assert set(reachable_states(task, "none", False)) == world_states(task, False, False)


@pytest.mark.parametrize("name", EXAMPLE_SPECS)
def test_reachable_states_from_other_seeds_and_within_a_bound(name):
    task = task_of(name)
    space = state_space(task, "declared", True)
    seeds = space.states[-2:]
    assert reachable_states(task, "declared", True, seeds) == \
        state_space(task, "declared", True, seeds).states
    assert reachable_states(task, "declared", True, max_states=len(space.states)) == \
        space.states
    with pytest.raises(LimitReached) as stopped:
        reachable_states(task, "declared", True, max_states=len(space.states) - 1)
    assert stopped.value.limit == "max_configurations"


@pytest.mark.parametrize("name", EXAMPLE_SPECS)
def test_recoverability_matches_brute_force(name):
    task = task_of(name)
    states = world_states(task)
    expected = recoverable_states(task, states)
    space = state_space(task, "declared", True)
    assert space.recoverable == frozenset(expected)
    lazy = Recoverability(task)
    assert {s for s in sorted(states) if s in lazy} == expected
    # asked in the other order, with the memo built differently
    lazy_reversed = Recoverability(task)
    assert {s for s in sorted(states, reverse=True) if s in lazy_reversed} == expected
    with_space = Recoverability(task, space)
    assert {s for s in states if s in with_space} == expected


def test_unsolvable_spec_has_no_recoverable_state():
    task = task_of("unsolvable")
    assert not state_space(task).recoverable
    assert task.initial not in Recoverability(task)
