"""The two memory layouts of the generated tick code (dense tuple, sparse pairs).

Small trees get a dense memory and large ones a sparse one, so the differential test
against BehaviorTree.CPP (small trees) exercises mostly the dense code. Here the sparse
code is checked against BehaviorTree.CPP on the same random trees, and the two layouts
against each other, tick by tick, on larger trees and on the world binding.
"""

from __future__ import annotations

import random

import pytest

from btsynth.bt import codegen
from btsynth.bt import control as control_module
from btsynth.bt.codegen import DENSE_LIMIT
from btsynth.bt.control import DEFERRED_DEPTH, MAX_DEPTH, compile_program
from btsynth.bt.nodes import Category, Node, Status, control
from btsynth.bt.randtree import name_leaves, random_tree
from btsynth.bt.scripted import _ScriptedBinding, compile_scripted
from btsynth.sim.tick import compile_tree
from tests.support.random_tasks import random_task, world_leaves
from tests.support.scripted_runs import Scripts, our_run, reference_run

pytest.importorskip("behaviortreepy")

TICKS = 8


def scripted_run(tree, scripts: Scripts, ticks: int, dense: bool):
    trace, _ = our_run(tree, scripts, ticks, dense)
    return trace


@pytest.mark.parametrize("block", range(2))
def test_sparse_memory_matches_behaviortree_cpp(block):
    for seed in range(block * 100, (block + 1) * 100):
        rng = random.Random(seed)
        tree = random_tree(rng, 3 + seed % 28)
        leaves = compile_scripted(tree).leaves
        script_seed = rng.random()
        ours = scripted_run(tree, Scripts(random.Random(script_seed), leaves), TICKS, False)
        theirs = reference_run(tree, Scripts(random.Random(script_seed), leaves), TICKS)
        assert ours == theirs, f"seed {seed}"


def test_layouts_agree_on_large_trees():
    for seed in range(30):
        rng = random.Random(1000 + seed)
        tree = random_tree(rng, 60 + 10 * seed)
        leaves = compile_scripted(tree).leaves
        script_seed = rng.random()
        dense = scripted_run(tree, Scripts(random.Random(script_seed), leaves), 12, True)
        sparse = scripted_run(tree, Scripts(random.Random(script_seed), leaves), 12, False)
        assert dense == sparse, f"seed {seed}"


def test_layout_follows_tree_size():
    small = compile_scripted(random_tree(random.Random(1), 10))
    large = compile_scripted(random_tree(random.Random(1), 8 * DENSE_LIMIT))
    assert small.layout.dense and small.initial_memory == (0,) * small.layout.slots
    assert not large.layout.dense and large.initial_memory == ()


def test_sparse_memory_keeps_only_nonzero_slots_sorted():
    tree = random_tree(random.Random(7), 400)
    exe = compile_scripted(tree, dense=False)
    scripts = Scripts(random.Random(7), exe.leaves)
    memory, seen_nonempty = exe.initial_memory, False
    for _ in range(40):
        status, memory = exe.tick(memory, scripts)
        slots = [slot for slot, _ in memory]
        assert slots == sorted(set(slots)) and all(value for _, value in memory)
        seen_nonempty |= bool(memory)
        if status is not Status.RUNNING:
            assert memory == () or any(n.kind == "SequenceWithMemory" for n in tree.walk())
    assert seen_nonempty


def _world_run(exe, task, seed: int) -> list:
    """15 ticks in `task`'s world, outcomes drawn from `seed`, restarting after each end:
    per tick the status, world, running actions and leaf log."""
    draw = random.Random(seed)
    world, memory, trace = task.initial, exe.initial_memory, []
    for _ in range(15):
        log: list = []
        status, world, memory = exe.tick(world, memory,
                                         lambda i, n: draw.randrange(n), log)
        trace.append((status, world, exe.running_actions(memory), tuple(log)))
        if status is not Status.RUNNING:
            world = task.initial
    return trace


def _assert_world_runs_agree(seeds: range, variants: tuple[dict, ...]) -> None:
    """For each seed, a random world tree compiled with each of `variants` (keyword
    arguments of compile_tree): the same runs, actions and memory slots."""
    for seed in seeds:
        rng = random.Random(seed)
        task = random_task(rng)
        tree = world_leaves(random_tree(rng, 10 + 3 * seed), rng)
        runs = []
        for options in variants:
            exe = compile_tree(tree, task, "any", **options)
            runs.append((_world_run(exe, task, seed), exe.actions, exe.slots))
        assert all(run == runs[0] for run in runs), f"seed {seed}"


def test_world_layouts_agree():
    _assert_world_runs_agree(range(40), ({"dense": True}, {"dense": False}))


def _chain(kind: str, depth: int, **ports) -> Node:
    node = Node("A", Category.ACTION)
    for _ in range(depth - 1):
        node = control(kind, node, **ports)
    return name_leaves(node)


@pytest.mark.parametrize("kind, ports", [
    ("Sequence", {}), ("ReactiveFallback", {}), ("SequenceWithMemory", {}),
    ("Parallel", {}), ("RetryUntilSuccessful", {"num_attempts": "2"}),
    ("KeepRunningUntilFailure", {}), ("Inverter", {}), ("ForceSuccess", {})])
def test_deepest_trees_tick_and_halt(kind, ports):
    """A chain as deep as the reader allows ticks (first calls included) and halts, and so
    does the deepest chain whose subtrees are compiled when first ticked."""
    for dense, depth in ((True, MAX_DEPTH), (False, MAX_DEPTH), (False, DEFERRED_DEPTH)):
        exe = compile_scripted(_chain(kind, depth, **ports), dense=dense, lazy_nodes=2)
        memory = exe.initial_memory
        for _ in range(3):
            status, memory = exe.tick(memory, lambda i: Status.RUNNING)
        assert status is Status.RUNNING and memory != exe.initial_memory
        log: list = []
        assert exe.halt(memory, log) == exe.initial_memory and log == [("halt", 0)]


NEVER_LAZY = 10**9  # no subtree is that large: everything compiled at once


def _assert_random_runs_match_behaviortree_cpp(seeds: range, base: int,
                                               layouts: tuple[tuple[bool, int], ...]) -> None:
    """For each seed, a random tree of 3-42 nodes under a random script: our runs, in each
    (dense, lazy_nodes) of `layouts`, tick by tick the same as BehaviorTree.CPP's."""
    for seed in seeds:
        rng = random.Random(base + seed)
        tree = random_tree(rng, 3 + seed % 40)
        leaves = compile_scripted(tree).leaves
        script_seed = rng.random()
        theirs = reference_run(tree, Scripts(random.Random(script_seed), leaves), TICKS)
        for dense, lazy_nodes in layouts:
            ours, _ = our_run(tree, Scripts(random.Random(script_seed), leaves), TICKS, dense,
                              lazy_nodes=lazy_nodes)
            assert ours == theirs, f"seed {seed}, dense {dense}, lazy from {lazy_nodes}"


@pytest.mark.parametrize("block", range(2))
def test_subtrees_compiled_when_first_ticked_match_behaviortree_cpp(block):
    """Every subtree with an action (from two nodes up) compiled on its first tick or halt:
    the same runs as BehaviorTree.CPP's, in both layouts."""
    _assert_random_runs_match_behaviortree_cpp(range(block * 60, (block + 1) * 60), 5000,
                                               ((True, 2), (False, 2)))


def test_world_trees_compiled_when_first_ticked_run_as_compiled_at_once():
    _assert_world_runs_agree(range(30), ({"lazy_nodes": 2}, {"lazy_nodes": NEVER_LAZY}))


def test_a_halt_before_the_first_tick_compiles_and_halts_the_subtree():
    """A memory from another compilation of the same tree halts a subtree this one has not
    compiled yet."""
    tree = _chain("Sequence", 80)
    running = compile_scripted(tree, lazy_nodes=2)
    memory = running.initial_memory
    for _ in range(2):
        _, memory = running.tick(memory, lambda i: Status.RUNNING)
    fresh = compile_scripted(tree, lazy_nodes=2)
    log: list = []
    assert fresh.halt(memory, log) == fresh.initial_memory and log == [("halt", 0)]


@pytest.mark.parametrize("block", range(2))
def test_children_ticked_through_block_functions_match_behaviortree_cpp(block, monkeypatch):
    """Every node of more than two children ticks them through block functions of two (and
    blocks of blocks): the same runs as BehaviorTree.CPP's."""
    monkeypatch.setattr(codegen, "BLOCK_CHILDREN", 2)
    monkeypatch.setattr(control_module, "BLOCK_CHILDREN", 2)
    _assert_random_runs_match_behaviortree_cpp(range(block * 40, (block + 1) * 40), 9000,
                                               ((True, NEVER_LAZY), (False, 2)))


def test_a_wide_node_compiles_to_functions_of_bounded_size():
    tree = control("ReactiveFallback", *(control("Sequence", Node("C", Category.CONDITION),
                                                 Node("A", Category.ACTION))
                                         for _ in range(600)))
    program = compile_program(name_leaves(tree), _ScriptedBinding())
    exe = compile_scripted(name_leaves(tree))
    status, _ = exe.tick(exe.initial_memory, lambda i: Status.FAILURE)
    assert status is Status.FAILURE
    longest = max(len(source.splitlines()) for source in program.source.split("\ndef "))
    assert longest < 20 * codegen.BLOCK_CHILDREN, longest


def wide_parallel(children: int, **thresholds: str) -> Node:
    return control("Parallel", *(control("Sequence", Node("C", Category.CONDITION),
                                         Node("A", Category.ACTION))
                                 for _ in range(children)), **thresholds)


@pytest.mark.parametrize("thresholds", [{}, {"success_count": "-3", "failure_count": "4"},
                                        {"success_count": "0", "failure_count": "0"}])
def test_a_wide_parallel_ticked_through_blocks_matches_behaviortree_cpp(thresholds):
    """600 children: three blocks at the shipped BLOCK_CHILDREN, the finished children's
    bits carried from block to block; the same runs as BehaviorTree.CPP's."""
    tree = name_leaves(wide_parallel(600, **thresholds))
    assert 600 > 2 * codegen.BLOCK_CHILDREN
    leaves = compile_scripted(tree).leaves
    theirs = reference_run(tree, Scripts(random.Random(5), leaves), TICKS)
    ours, _ = our_run(tree, Scripts(random.Random(5), leaves), TICKS)
    assert ours == theirs


def test_a_wide_parallel_compiles_to_source_linear_in_its_children():
    """No function beyond a block of children, and no bit set written out per child (a
    literal per child grew the source with the square of the children)."""
    lengths = []
    for children in (1000, 2000):
        program = compile_program(name_leaves(wide_parallel(children)), _ScriptedBinding())
        functions = program.source.split("\ndef ")
        assert max(len(f.splitlines()) for f in functions) < 20 * codegen.BLOCK_CHILDREN
        lengths.append(len(program.source))
    assert lengths[1] < 2.1 * lengths[0], lengths


@pytest.mark.slow
def test_a_parallel_of_20000_children_compiles_and_ticks():
    """Its bit sets have more than 4,300 decimal digits (Python refuses to write such an
    int in decimal: it was a ValueError)."""
    exe = compile_scripted(name_leaves(wide_parallel(20_000, failure_count="1")))
    status, _ = exe.tick(exe.initial_memory, lambda i: Status.FAILURE)
    assert status is Status.FAILURE
