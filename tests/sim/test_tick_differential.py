"""Our tick engine against the real BehaviorTree.CPP v4 (behaviortreepy), tick by tick."""

from __future__ import annotations

import random

import pytest

from btsynth.bt.randtree import random_tree
from btsynth.bt.scripted import compile_scripted
from tests.support.node_tables import TABLES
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


@pytest.mark.parametrize("t", TABLES, ids=[t.name for t in TABLES])
def test_table_trees_match_behaviortree_cpp_on_random_scripts(t):
    """The trees of the tick-expectation tables (every node kind, its edge-case ports) beyond
    their rows: 40 random scripts of 10 ticks each."""
    tree = t.named_tree
    leaves = compile_scripted(tree).leaves
    for seed in range(40):
        ours, _ = our_run(tree, Scripts(random.Random(seed), leaves), 10)
        theirs = reference_run(tree, Scripts(random.Random(seed), leaves), 10)
        assert ours == theirs, f"script seed {seed}"
