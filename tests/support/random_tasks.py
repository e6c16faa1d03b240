"""Random ground tasks and trees over their atoms, for the engine and explorer cross-checks."""

from __future__ import annotations

import random

from btsynth.bt import randtree
from btsynth.bt.nodes import Node
from btsynth.domain.model import Atom, ObjectDecl, Predicate, Skill, Spec
from btsynth.task.ground import GroundDisturbance, GroundOutcome, GroundSkill, GroundTask

N_ATOMS = 6


def random_task(rng: random.Random) -> GroundTask:
    """Atoms f0..f5, skills a0..a5 with random masks, durations, failures; disturbances."""
    predicates = tuple(Predicate(f"f{i}", (), f"F{i}") for i in range(N_ATOMS))
    skills = tuple(Skill(f"a{i}", (), (), (), f"A{i}") for i in range(N_ATOMS))
    spec = Spec("random", "random", (), (ObjectDecl("o", "object"),), predicates, skills,
                (), ())

    def bit() -> int:
        return 1 << rng.randrange(N_ATOMS)

    ground_skills = []
    for i in range(N_ATOMS):
        pre = bit() if rng.random() < 0.6 else 0
        neg = bit() & ~pre if rng.random() < 0.3 else 0
        add, delete = bit(), bit()
        failures = (GroundOutcome("broke", bit(), 0),) if rng.random() < 0.4 else ()
        ground_skills.append(GroundSkill(f"a{i}", (), pre, neg, add, delete & ~add,
                                         rng.randrange(3), 1.0, failures))
    disturbances = tuple(GroundDisturbance(f"d{i}", (), bit(), 0, 0, bit())
                         for i in range(2))
    atoms = tuple(Atom(f"f{i}") for i in range(N_ATOMS))
    goal = bit() | bit()
    return GroundTask(spec, atoms, frozenset(), rng.getrandbits(N_ATOMS), goal, 0,
                      tuple(ground_skills), disturbances)


def world_leaves(tree: Node, rng: random.Random) -> Node:
    return randtree.world_leaves(tree, rng, N_ATOMS)
