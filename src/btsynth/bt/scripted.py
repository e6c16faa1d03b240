"""The scripted binding of the tick engine: every leaf returns what a script says.

Used to compare our control semantics with BehaviorTree.CPP's (the differential test, the
tick benchmark). Leaves are the domain Condition/Action nodes in pre-order, numbered from 0.
The log receives ("tick", i) for a condition, ("start", i) / ("running", i) for an action
ticked while idle / while RUNNING, and ("halt", i) when a RUNNING action is halted.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from btsynth.bt.control import (FRESH_MEMORY, RUNNING, Compiled, Memory, compile_program,
                                freeze, thaw)
from btsynth.bt.nodes import Category, Node, Status
from btsynth.bt.tick import STATUS

Script = Callable[[int], int]  # leaf index -> RUNNING / SUCCESS / FAILURE (Status or int)


class _Context:
    __slots__ = ("script", "log", "reads")

    def __init__(self, script: Script, log: list | None):
        self.script = script
        self.log = log
        self.reads = 0  # scripted leaves read no world; kept for the context's shape


class _ScriptedBinding:
    def __init__(self) -> None:
        self.leaves: list[Node] = []

    def leaf(self, node: Node, allocate) -> Compiled:
        index = len(self.leaves)
        self.leaves.append(node)
        if node.category is Category.CONDITION:
            return _condition(index)
        return _action(index, allocate())


def _condition(index: int) -> Compiled:
    def tick(m: dict, c: _Context) -> int:
        if c.log is not None:
            c.log.append(("tick", index))
        return c.script(index)
    return Compiled(tick)


def _action(index: int, slot: int) -> Compiled:
    def tick(m: dict, c: _Context) -> int:
        if c.log is not None:
            c.log.append(("running" if m.get(slot) else "start", index))
        status = c.script(index)
        m[slot] = 1 if status == RUNNING else 0
        return status

    def halt(m: dict, c: _Context) -> None:
        m[slot] = 0
        if c.log is not None:
            c.log.append(("halt", index))
    return Compiled(tick, halt, slot)


@dataclass(frozen=True)
class ScriptedExecutable:
    tree: Node
    leaves: tuple[Node, ...]
    initial_memory: Memory
    root: Compiled

    def tick(self, memory: Memory, script: Script, log: list | None = None
             ) -> tuple[Status, Memory]:
        m = thaw(memory)
        status = self.root.tick(m, _Context(script, log))
        return STATUS[status], freeze(m)

    def halt(self, memory: Memory, log: list | None = None) -> Memory:
        """Halt the whole tree (BehaviorTree.CPP's haltTree)."""
        m = thaw(memory)
        root = self.root
        if root.slot is not None and root.halt is not None and m.get(root.slot, 0) & 1:
            root.halt(m, _Context(_no_script, log))
        return freeze(m)


def _no_script(index: int) -> int:
    raise AssertionError("halting ticks no leaf")


def compile_scripted(tree: Node) -> ScriptedExecutable:
    binding = _ScriptedBinding()
    program = compile_program(tree, binding)
    return ScriptedExecutable(tree, tuple(binding.leaves), FRESH_MEMORY, program.root)
