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

from btsynth.bt.randtree import random_tree
from btsynth.domain.load import load_domain
from btsynth.sim.tick import compile_tree
from btsynth.synth.generate import Request, generate
from btsynth.task.ground import ground
from btsynth.task.statespace import reachable_states
from btsynth.verify.explore import explore
from tests.support.catalogue import ALL_DOMAINS, domain_id
from tests.support.random_tasks import N_ATOMS, random_task, world_leaves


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
