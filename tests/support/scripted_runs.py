"""Scripted leaves and the runs of one tree in our engine and in BehaviorTree.CPP, tick by
tick, for the differential engine tests."""

from __future__ import annotations

import random

from btsynth.bt.control import LAZY_NODES
from btsynth.bt.nodes import Category, Status
from btsynth.bt.scripted import compile_scripted
from btsynth.sim.reference import ReferenceTree

SCRIPT_LENGTH = 7


class Scripts:
    """Per-leaf cyclic status scripts; each engine consumes its own copy."""

    def __init__(self, rng: random.Random, leaves):
        self.table = []
        for leaf in leaves:
            choices = ((Status.SUCCESS, Status.FAILURE) if leaf.category is Category.CONDITION
                       else (Status.RUNNING, Status.RUNNING, Status.SUCCESS, Status.FAILURE))
            self.table.append([rng.choice(choices) for _ in range(SCRIPT_LENGTH)])
        self.position = [0] * len(self.table)

    def __call__(self, index: int) -> Status:
        k = self.position[index]
        self.position[index] = k + 1
        return self.table[index][k % SCRIPT_LENGTH]


def reference_run(tree, scripts: Scripts, ticks: int):
    events: list = []

    def condition(i):
        events.append(("tick", i))
        return scripts(i)

    def start(i):
        events.append(("start", i))
        return scripts(i)

    def running(i):
        events.append(("running", i))
        return scripts(i)

    reference = ReferenceTree(tree, condition, start, running,
                              lambda i: events.append(("halt", i)))
    trace = []
    for _ in range(ticks):
        status = reference.tick()
        trace.append((status, tuple(events)))
        events.clear()
    reference.halt()
    trace.append(("halt", tuple(events)))
    return trace


def our_run(tree, scripts: Scripts, ticks: int, dense: bool | None = None,
            lazy_nodes: int = LAZY_NODES):
    """(trace of our engine, whether halting reset the memory or only a
    SequenceWithMemory could keep it); `dense`: the memory layout, default by tree size;
    `lazy_nodes`: the size from which subtrees are compiled when first ticked."""
    exe = compile_scripted(tree, dense=dense, lazy_nodes=lazy_nodes)
    memory = exe.initial_memory
    trace = []
    for _ in range(ticks):
        log: list = []
        status, memory = exe.tick(memory, scripts, log)
        trace.append((status, tuple(log)))
    log = []
    memory = exe.halt(memory, log)
    trace.append(("halt", tuple(log)))
    return trace, memory == exe.initial_memory or _only_sequence_with_memory(tree)


def _only_sequence_with_memory(tree) -> bool:
    return any(n.kind == "SequenceWithMemory" for n in tree.walk())
