"""Our tick engine against the real BehaviorTree.CPP v4 (behaviortreepy), tick by tick."""

from __future__ import annotations

import random

import pytest

from btsynth.bt.nodes import Category, Node, control
from btsynth.bt.randtree import name_leaves, random_tree
from btsynth.bt.scripted import compile_scripted
from tests.support.scripted_runs import Scripts, our_run, reference_run

btcpp = pytest.importorskip("behaviortreepy")

TREES = 520
TICKS = 8


def _compare(seed: int, size: int) -> None:
    rng = random.Random(seed)
    tree = random_tree(rng, size)
    leaves = compile_scripted(tree).leaves
    assert [leaf.name for leaf in leaves] == [f"L{i}" for i in range(len(leaves))]
    script_seed = rng.random()
    ours, fresh_after_halt = our_run(tree, Scripts(random.Random(script_seed), leaves), TICKS)
    theirs = reference_run(tree, Scripts(random.Random(script_seed), leaves), TICKS)
    for k, (mine, ref) in enumerate(zip(ours, theirs, strict=True)):
        assert mine == ref, f"seed {seed}, tick {k}: ours {mine} vs BT.CPP {ref}"
    assert fresh_after_halt, f"seed {seed}: halted memory differs from fresh memory"


@pytest.mark.parametrize("block", range(4))
def test_random_trees_match_behaviortree_cpp(block):
    per_block = TREES // 4
    for seed in range(block * per_block, (block + 1) * per_block):
        _compare(seed, 3 + seed % 28)


def test_every_supported_kind_is_exercised():
    kinds = set()
    for seed in range(TREES):
        kinds |= {n.kind for n in random_tree(random.Random(seed), 3 + seed % 28).walk()}
    assert {"Sequence", "SequenceWithMemory", "ReactiveSequence", "Fallback", "ReactiveFallback",
            "Parallel", "Inverter", "ForceSuccess", "ForceFailure", "RetryUntilSuccessful",
            "Repeat", "KeepRunningUntilFailure", "AlwaysSuccess", "AlwaysFailure", "SubTree",
            "C", "A"} <= kinds


def _edge_trees():
    k = control

    def A():  # noqa: N802
        return Node("A", Category.ACTION)

    def C():  # noqa: N802
        return Node("C", Category.CONDITION)
    trees = [
        k("Parallel", A(), A(), A(), success_count="0", failure_count="2"),
        k("Parallel", A(), C(), A(), success_count="2", failure_count="0"),
        k("Parallel", A(), A(), success_count="-1", failure_count="-1"),
        k("RetryUntilSuccessful", A(), num_attempts="0"),
        k("Repeat", C(), num_cycles="0"),
        k("Repeat", A(), num_cycles="-1"),
        k("RetryUntilSuccessful", k("Sequence", C(), A()), num_attempts="-1"),
        k("ReactiveFallback", C(), k("SequenceWithMemory", A(), C(), A())),
        k("ReactiveSequence", A(), A(), A()),
        k("ReactiveFallback", A(), A(), C()),
        k("Sequence", k("SequenceWithMemory", C(), C(), A()), k("KeepRunningUntilFailure", A())),
        k("Fallback", k("ForceFailure", A()), k("ForceSuccess", C()), A()),
    ]
    return [name_leaves(t) for t in trees]


@pytest.mark.parametrize("index", range(12))
def test_edge_cases_match_behaviortree_cpp(index):
    tree = _edge_trees()[index]
    leaves = compile_scripted(tree).leaves
    for seed in range(40):
        ours, _ = our_run(tree, Scripts(random.Random(seed), leaves), 10)
        theirs = reference_run(tree, Scripts(random.Random(seed), leaves), 10)
        assert ours == theirs, f"script seed {seed}"
