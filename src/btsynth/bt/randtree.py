"""Seeded random behavior trees over every built-in node kind, for testing and benchmarks.

Leaves are scripted placeholders: Condition `C` and Action `A` without ports, named `L0`,
`L1`, ... in pre-order (the scripted binding numbers its leaves the same way), plus the
built-in AlwaysSuccess / AlwaysFailure.
"""

from __future__ import annotations

import random
from dataclasses import replace

from btsynth.bt.nodes import Category, Node, control

CONDITION_KIND = "C"
ACTION_KIND = "A"
CONTROLS = ("Sequence", "SequenceWithMemory", "ReactiveSequence", "Fallback",
            "ReactiveFallback", "Parallel")
DECORATORS = ("Inverter", "ForceSuccess", "ForceFailure", "RetryUntilSuccessful", "Repeat",
              "KeepRunningUntilFailure", "SubTree")
LOOP_COUNTS = ("-1", "1", "2", "3")


def _parallel_threshold(rng: random.Random, n: int) -> str:
    value = rng.randint(1, n)
    return str(value if rng.random() < 0.6 else value - n - 1)  # negative: n + 1 + x


class _Generator:
    def __init__(self, rng: random.Random, builtin_leaves: bool, actions: bool):
        self.rng = rng
        self.builtin_leaves = builtin_leaves
        self.actions = actions
        self.subtrees = 0

    def leaf(self) -> Node:
        r = self.rng.random()
        if self.builtin_leaves and r < 0.1:
            return control("AlwaysSuccess" if r < 0.05 else "AlwaysFailure")
        if self.actions and r < 0.55:
            return Node(ACTION_KIND, Category.ACTION)
        return Node(CONDITION_KIND, Category.CONDITION)

    def split(self, budget: int, parts: int) -> list[int]:
        cuts = sorted(self.rng.sample(range(1, budget), parts - 1))
        return [b - a for a, b in zip([0] + cuts, cuts + [budget], strict=True)]

    def tree(self, budget: int) -> Node:
        rng = self.rng
        if budget <= 1:
            return self.leaf()
        if budget == 2 or rng.random() < 0.25:
            kind = rng.choice(DECORATORS)
            child = self.tree(budget - 1)
            if kind == "SubTree":
                self.subtrees += 1
                return Node("SubTree", Category.SUBTREE, (child,),
                            (("ID", f"Sub{self.subtrees}"),))
            if kind == "RetryUntilSuccessful":
                return control(kind, child, num_attempts=rng.choice(LOOP_COUNTS))
            if kind == "Repeat":
                return control(kind, child, num_cycles=rng.choice(LOOP_COUNTS))
            return control(kind, child)
        parts = rng.randint(2, min(6, budget - 1))
        children = [self.tree(b) for b in self.split(budget - 1, parts)]
        kind = rng.choice(CONTROLS)
        if kind == "Parallel":
            success = _parallel_threshold(rng, len(children))
            failure = _parallel_threshold(rng, len(children))
            return control(kind, *children, success_count=success, failure_count=failure)
        return control(kind, *children)


def _name_leaves(node: Node, counter: list[int]) -> Node:
    if node.kind in (CONDITION_KIND, ACTION_KIND):
        counter[0] += 1
        return replace(node, name=f"L{counter[0] - 1}")
    if not node.children:
        return node
    return replace(node, children=tuple(_name_leaves(c, counter) for c in node.children))


def name_leaves(tree: Node) -> Node:
    """The tree with its `C`/`A` leaves named L0, L1, ... in pre-order."""
    return _name_leaves(tree, [0])


def random_tree(rng: random.Random, size: int, builtin_leaves: bool = True,
                actions: bool = True) -> Node:
    """A random tree of about `size` nodes (exactly `size`, counting SubTree nodes)."""
    return name_leaves(_Generator(rng, builtin_leaves, actions).tree(max(1, size)))


def world_leaves(tree: Node, rng: random.Random, n_atoms: int) -> Node:
    """The tree with its `C`/`A` placeholders replaced, in pre-order, by random world leaves:
    a condition `F<i>` (inverted 30% of the time) or an action `A<i>`, for i < `n_atoms`."""
    def fill(node: Node) -> Node:
        if node.kind == CONDITION_KIND:
            test = Node(f"F{rng.randrange(n_atoms)}", Category.CONDITION)
            return control("Inverter", test) if rng.random() < 0.3 else test
        if node.kind == ACTION_KIND:
            return Node(f"A{rng.randrange(n_atoms)}", Category.ACTION)
        return replace(node, children=tuple(fill(c) for c in node.children))
    return fill(tree)
