"""The region of attraction's two searches agree where both apply (no disturbances)."""

from __future__ import annotations

import random

import pytest

from btsynth.bt.randtree import random_tree
from btsynth.domain.load import load_domain
from btsynth.sim.tick import compile_tree
from btsynth.synth.generate import Request, generate
from btsynth.task.ground import ground
from btsynth.task.statespace import Recoverability, state_space
from btsynth.verify.explore import explore
from btsynth.verify.verifier import _bad_starts_by_config, _bad_starts_by_node, _tick_facts
from tests.support.catalogue import ALL_DOMAINS, domain_id
from tests.support.random_tasks import N_ATOMS, random_task, world_leaves


def bad_configurations(graph, facts, rec: Recoverability) -> set[int]:
    """Configurations with a tick into a dead end or false success, or stuck (not reaching
    goal-SUCCESS in a recoverable world), as the verifier defines them."""
    stuck = {c for c in range(graph.size)
             if not facts.good[c] and rec.recoverable(graph.world[c])}
    return set(facts.sources["dead_end"]) | set(facts.sources["false_success"]) | stuck


def assert_searches_agree(exe, task, starts) -> int:
    graph = explore(exe, task, starts, False, 100_000)
    assert not graph.dist_target
    rec = Recoverability(task)
    facts = _tick_facts(task, graph, rec)
    bad = bad_configurations(graph, facts, rec)
    by_config = _bad_starts_by_config(graph, bad, facts.offsets, facts.preds)
    by_node = _bad_starts_by_node(graph, bad, facts.offsets, facts.preds)
    assert [by_config[c] for c in graph.starts] == [by_node[c] for c in graph.starts]
    return sum(by_node[c] for c in graph.starts)


@pytest.mark.parametrize("paths", ALL_DOMAINS[:4], ids=[domain_id(p) for p in ALL_DOMAINS[:4]])
def test_shipped_domains(paths):
    task = ground(load_domain([str(p) for p in paths]))
    tree = generate(task, Request(method="backchain")).tree
    exe = compile_tree(tree, task, "declared")
    assert_searches_agree(exe, task, state_space(task, "declared", True).states)


def test_random_trees():
    bad_starts = 0
    for seed in range(60):
        rng = random.Random(seed)
        task = random_task(rng)
        tree = world_leaves(random_tree(rng, 4 + seed % 20), rng)
        exe = compile_tree(tree, task, ("none", "declared", "any")[seed % 3])
        bad_starts += assert_searches_agree(exe, task, tuple(range(1 << N_ATOMS)))
    assert bad_starts > 0  # the comparison is not vacuous


@pytest.mark.parametrize("paths", ALL_DOMAINS[:3], ids=[domain_id(p) for p in ALL_DOMAINS[:3]])
def test_bulk_recoverability_agrees_with_one_by_one(paths):
    task = ground(load_domain([str(p) for p in paths]))
    space = state_space(task, "declared", False)
    everything = state_space(task, "declared", True).states  # some lie outside `space`
    for with_space in (space, None):
        bulk = Recoverability(task, with_space).of(everything)
        single = Recoverability(task, with_space)
        assert bulk == {w: single.recoverable(w) for w in everything}
    assert any(bulk.values()) and set(everything) - set(space.states)
