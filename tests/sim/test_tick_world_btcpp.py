"""The world binding against BehaviorTree.CPP running the same world model in Python leaves.

The BT.CPP side gets an independent, plain implementation of docs/design.md §5 (this file);
both must give the same statuses, events and world states, tick by tick, for the same
outcome choices.
"""

from __future__ import annotations

import random
from dataclasses import replace

import pytest

from btsynth.bt.nodes import BUILTINS, Category, Node, Status
from btsynth.bt.randtree import ACTION_KIND, CONDITION_KIND, random_tree
from btsynth.sim.tick import compile_tree
from btsynth.synth import idioms as build
from tests.support.pick_place import lit, pick_place_spec, pick_place_task

pytest.importorskip("behaviortreepy")
from btsynth.sim.reference import ReferenceTree  # noqa: E402

SPEC = pick_place_spec()
TASK = pick_place_task()
CONDITIONS = ("robot_at(origin)", "robot_at(goal)", "object_at(box, origin)",
              "object_at(box, goal)", "holding(box)", "hand_empty", "not hand_empty",
              "battery_ok", "not holding(box)")
ACTIONS = (("MoveTo", ("origin", "goal")), ("MoveTo", ("goal", "origin")),
           ("Pick", ("box", "origin")), ("Pick", ("box", "goal")),
           ("Place", ("box", "goal")), ("Place", ("box", "origin")),
           ("MoveTo", ("goal", "goal")))  # the last is not a ground skill: always fails


def world_tree(rng: random.Random, size: int) -> Node:
    """A random control structure whose leaves are this task's conditions and actions."""
    def fill(node: Node) -> Node:
        if node.kind == CONDITION_KIND:
            return build.literal(SPEC, lit(rng.choice(CONDITIONS)))
        if node.kind == ACTION_KIND:
            name, args = rng.choice(ACTIONS)
            return build.action(SPEC, name, args)
        return replace(node, children=tuple(fill(c) for c in node.children))
    return fill(random_tree(rng, size))


class PlainWorld:
    """docs/design.md §5 written out directly, for BT.CPP's leaves."""

    def __init__(self, tree: Node, world: int, choose, failures: str):
        self.world = world
        self.choose = choose
        self.events: list = []
        self.leaves = [n for n in tree.walk()
                       if n.kind not in BUILTINS and n.category in (Category.CONDITION,
                                                                    Category.ACTION)]
        self.action_index = {}
        for leaf_index, node in enumerate(self.leaves):
            if node.category is Category.ACTION:
                self.action_index[leaf_index] = len(self.action_index)
        self.progress: dict[int, int] = {}
        self.failures = failures

    def skill(self, leaf: int):
        node = self.leaves[leaf]
        return TASK.skill(SPEC.skill(node.kind).name, tuple(v for _, v in node.ports))

    def condition(self, leaf: int) -> Status:
        node = self.leaves[leaf]
        atom = lit(f"{SPEC.predicates[[p.node_id for p in SPEC.predicates].index(node.kind)].name}"
                   + (f"({', '.join(v for _, v in node.ports)})" if node.ports else "")).atom
        return Status.SUCCESS if TASK.holds(atom, self.world) else Status.FAILURE

    def start(self, leaf: int) -> Status:
        i, skill = self.action_index[leaf], self.skill(leaf)
        if skill is None or not skill.applicable(self.world):
            self.events.append(("fail_start", i))
            return Status.FAILURE
        self.events.append(("start", i))
        if skill.duration == 0:
            return self.complete(leaf)
        self.progress[leaf] = 1
        return Status.RUNNING

    def running(self, leaf: int) -> Status:
        skill = self.skill(leaf)
        if self.progress[leaf] < skill.duration:
            self.progress[leaf] += 1
            self.events.append(("running", self.action_index[leaf]))
            return Status.RUNNING
        del self.progress[leaf]
        return self.complete(leaf)

    def complete(self, leaf: int) -> Status:
        i, skill = self.action_index[leaf], self.skill(leaf)
        if not skill.applicable(self.world):
            self.events.append(("fail_complete", i))
            return Status.FAILURE
        outcomes = [(skill.add, skill.delete, Status.SUCCESS)]
        if self.failures != "none":
            outcomes += [(f.add, f.delete, Status.FAILURE) for f in skill.failures]
        if self.failures == "any":
            outcomes.append((0, 0, Status.FAILURE))
        k = self.choose(i, len(outcomes)) if len(outcomes) > 1 else 0
        add, delete, status = outcomes[k]
        self.world = (self.world & ~delete) | add
        self.events.append(("complete", i, k))
        return status

    def halted(self, leaf: int) -> None:
        self.progress.pop(leaf, None)
        self.events.append(("halt", self.action_index[leaf]))


def chooser(seed: float):
    rng = random.Random(seed)
    return lambda i, n: rng.randrange(n)


def compare(tree: Node, seed: float, failures: str, ticks: int = 12) -> None:
    exe = compile_tree(tree, TASK, failures)
    plain = PlainWorld(tree, TASK.initial, chooser(seed), failures)
    reference = ReferenceTree(tree, plain.condition, plain.start, plain.running, plain.halted)
    ours_choose = chooser(seed)
    world, memory = TASK.initial, exe.initial_memory
    for k in range(ticks):
        log: list = []
        status, world, memory = exe.tick(world, memory, ours_choose, log)
        theirs = reference.tick()
        assert (status, log, world) == (theirs, plain.events, plain.world), f"tick {k}"
        plain.events.clear()
        if k % 5 == 4:  # a disturbance between ticks, applied to both worlds
            world ^= 1 << (k % len(TASK.atoms))
            plain.world = world


def ppa_tree() -> Node:
    cond = lambda t: build.literal(SPEC, lit(t))  # noqa: E731
    return build.ppa(cond("object_at(box, goal)"), [(
        [build.ppa(cond("holding(box)"), [(
            [build.ppa(cond("robot_at(origin)"),
                       [([cond("robot_at(goal)")],
                         build.action(SPEC, "MoveTo", ("goal", "origin")))]),
             cond("object_at(box, origin)"), cond("hand_empty")],
            build.action(SPEC, "Pick", ("box", "origin")))]),
         build.ppa(cond("robot_at(goal)"), [([cond("robot_at(origin)")],
                                             build.action(SPEC, "MoveTo", ("origin", "goal")))])],
        build.action(SPEC, "Place", ("box", "goal")))])


@pytest.mark.parametrize("failures", ["none", "declared", "any"])
def test_backchained_tree_matches_behaviortree_cpp(failures):
    for seed in range(5):
        compare(ppa_tree(), seed, failures)


def test_random_world_trees_match_behaviortree_cpp():
    for seed in range(120):
        rng = random.Random(1000 + seed)
        compare(world_tree(rng, 4 + seed % 25), rng.random(), ("declared", "any")[seed % 2])
