"""h2 mutexes: the worklist fixpoint equals the plain one (every transition applied until
nothing changes), and the h2 pairs of some skills' success outcomes never exclude a pair of
atoms those skills can make true together."""

from __future__ import annotations

import random

import pytest

from btsynth.domain.load import load_domain
from btsynth.synth.backchain.literals import bits
from btsynth.synth.backchain.reachability import (
    Mutexes,
    mutexes,
    skill_mutexes,
    world_transitions,
)
from btsynth.task.ground import GroundTask, ground
from tests.support.catalogue import HOUSEHOLD, pddl_pair, spec_path
from tests.support.random_tasks import random_task

SMALL = {
    "sussman": (spec_path("sussman"),),
    "conflict": (spec_path("conflict"),),
    "pick_place": (spec_path("conflict").parents[2] / "domains" / "pick_place.yaml",),
    "warehouse": (spec_path("conflict").parents[2] / "domains" / "warehouse.yaml",),
    "four_blocks": pddl_pair("blocksworld", "four_blocks"),
}


def plain_h2(task: GroundTask) -> Mutexes:
    """h2 by its definition: sweep every transition until no pair is added. A transition whose
    preconditions are pairwise reachable makes each added atom reachable with the other added
    atoms and with every reachable atom that is reachable with all its preconditions and that
    it does not touch."""
    n = len(task.atoms)
    pairs = {(p, q) for p in bits(task.initial) for q in bits(task.initial)}
    changed = True
    while changed:
        changed = False
        for t in world_transitions(task):
            pre = bits(t.pre)
            if not all((p, q) in pairs for p in pre for q in pre):
                continue
            survivors = [q for q in range(n) if not (t.add | t.delete) >> q & 1
                         and (q, q) in pairs and all((p, q) in pairs for p in pre)]
            for p in bits(t.add):
                for q in list(bits(t.add)) + survivors:
                    for pair in ((p, q), (q, p)):
                        if pair not in pairs:
                            pairs.add(pair)
                            changed = True
    partners = [0] * n
    for p, q in pairs:
        partners[p] |= 1 << q
    reachable = sum(1 << p for p in range(n) if (p, p) in pairs)
    return Mutexes(reachable, tuple(partners))


@pytest.mark.parametrize("name", sorted(SMALL))
def test_worklist_h2_equals_the_plain_fixpoint(name):
    task = ground(load_domain([str(p) for p in SMALL[name]]))
    assert mutexes(task) == plain_h2(task)


def test_worklist_h2_equals_the_plain_fixpoint_on_random_tasks():
    rng = random.Random(15)
    for _ in range(300):
        task = random_task(rng)
        assert mutexes(task) == plain_h2(task), task


def _reachable_by(task: GroundTask, skills: frozenset[int]) -> set[int]:
    seen, frontier = {task.initial}, [task.initial]
    while frontier:
        state = frontier.pop()
        for k in skills:
            skill = task.skills[k]
            if skill.applicable(state) and skill.apply(state) not in seen:
                seen.add(skill.apply(state))
                frontier.append(skill.apply(state))
    return seen


def test_skill_mutexes_are_sound_for_their_skills_and_at_least_the_worlds():
    rng = random.Random(7)
    for _ in range(300):
        task = random_task(rng)
        skills = frozenset(k for k in range(len(task.skills)) if rng.random() < 0.7)
        mutex = skill_mutexes(task, skills)
        for state in _reachable_by(task, skills):
            assert mutex.consistent(state, 0), (task, skills, state)
        world = mutexes(task)
        assert all(mine & ~theirs == 0 for mine, theirs in zip(mutex.partners, world.partners,
                                                                strict=True))


@pytest.mark.slow
def test_worklist_h2_equals_the_plain_fixpoint_on_the_household():
    task = ground(load_domain([str(HOUSEHOLD)]))
    assert mutexes(task) == plain_h2(task)
