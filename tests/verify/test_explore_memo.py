"""The verifier's tick memo against plain ticking: the same configuration graph, exactly.

`explore` reuses one tick's outcomes for every configuration whose memory is the same and
whose world agrees on the bits that tick read and wrote (`Executable.tick_reads`). An
executable without `tick_reads` is ticked for every configuration; both searches must
build identical graphs (same ids, edges, labels, terminals and parents), on the shipped
domains and on random trees with every node kind, failures and disturbances.
"""

from __future__ import annotations

import random

import pytest

from btsynth.bt import randtree
from btsynth.bt.nodes import Node
from btsynth.bt.randtree import random_tree
from btsynth.domain.load import load_domain
from btsynth.domain.model import Atom, ObjectDecl, Predicate, Skill, Spec
from btsynth.sim.tick import compile_tree
from btsynth.synth.generate import Request, generate
from btsynth.task.ground import GroundDisturbance, GroundOutcome, GroundSkill, GroundTask, ground
from btsynth.task.statespace import reachable_states
from btsynth.verify.explore import explore
from tests.support.catalogue import ALL_DOMAINS, domain_id

N_ATOMS = 6


class Untraced:
    """The same executable without `tick_reads`: the search ticks every configuration."""

    def __init__(self, exe):
        self.exe = exe
        self.initial_memory = exe.initial_memory
        self.actions = exe.actions

    def tick(self, world, memory, choose, log=None):
        return self.exe.tick(world, memory, choose, log)


def graph_fields(graph) -> dict:
    return {name: (list(value) if not isinstance(value, tuple) else value)
            for name, value in vars(graph).items()}


def assert_same_graph(exe, task, starts, disturbances: bool) -> int:
    memoised = explore(exe, task, starts, disturbances, 200_000)
    plain = explore(Untraced(exe), task, starts, disturbances, 200_000)
    assert graph_fields(memoised) == graph_fields(plain)
    return memoised.size


@pytest.mark.parametrize("paths", ALL_DOMAINS, ids=[domain_id(p) for p in ALL_DOMAINS])
def test_shipped_domains_same_graph(paths):
    task = ground(load_domain([str(p) for p in paths]))
    tree = generate(task, Request(method="backchain")).tree
    for failures in ("declared", "any"):
        exe = compile_tree(tree, task, failures)
        assert_same_graph(exe, task, (task.initial,), True)
        assert_same_graph(exe, task, reachable_states(task, failures, True), True)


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


@pytest.mark.parametrize("block", range(4))
def test_random_trees_same_graph(block):
    explored = 0
    for seed in range(block * 40, (block + 1) * 40):
        rng = random.Random(seed)
        task = random_task(rng)
        tree = world_leaves(random_tree(rng, 4 + seed % 20), rng)
        exe = compile_tree(tree, task, ("none", "declared", "any")[seed % 3])
        explored += assert_same_graph(exe, task, tuple(range(1 << N_ATOMS)), seed % 2 == 0)
    assert explored > 40 * 64  # the searches did explore beyond the start configurations
