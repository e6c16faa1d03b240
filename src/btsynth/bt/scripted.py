"""The scripted binding of the tick engine: every leaf returns what a script says.

Used to compare our control semantics with BehaviorTree.CPP's (the differential test, the
tick benchmark). Leaves are the domain Condition/Action nodes in pre-order, numbered from 0.
The log receives ("tick", i) for a condition, ("start", i) / ("running", i) for an action
ticked while idle / while RUNNING, and ("halt", i) when a RUNNING action is halted.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from btsynth.bt.codegen import Generator, Memory, MemoryLayout
from btsynth.bt.control import RUNNING, Compiled, compile_program, leaf_halt
from btsynth.bt.nodes import Node, Status
from btsynth.common import Event

_TICK, _START, _RUNNING = Event.TICK.value, Event.START.value, Event.RUNNING.value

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

    def register(self, node: Node, slot: int | None) -> tuple[int, int | None]:
        self.leaves.append(node)
        return len(self.leaves) - 1, slot

    def leaf(self, node: Node, registered: tuple[int, int | None], gen: Generator
             ) -> Compiled:
        index, slot = registered
        if slot is None:
            return _condition(index)
        return _action(index, slot, gen)


def _condition(index: int) -> Compiled:
    def tick(m, c: _Context) -> int:
        if c.log is not None:
            c.log.append((_TICK, index))
        return c.script(index)
    return Compiled(tick, lines=("if c.log is not None:",
                                 f"    c.log.append(({_TICK!r}, {index}))",
                                 f"s = c.script({index})"))


def _action(index: int, slot: int, gen: Generator) -> Compiled:
    dense = gen.dense  # the memory layout: a list, or a dict that holds no 0

    def tick(m, c: _Context) -> int:
        if c.log is not None:
            c.log.append((_RUNNING if (m[slot] if dense else slot in m) else _START, index))
        status = c.script(index)
        if status == RUNNING:
            m[slot] = 1
        elif dense:
            m[slot] = 0
        else:
            m.pop(slot, None)
        return status

    halt = leaf_halt(slot, index, dense)
    lines = ("if c.log is not None:",  # `tick`, inlined into the parent's generated code
             f"    c.log.append(({_RUNNING!r} if {gen.get(slot)} else {_START!r}, {index}))",
             f"s = c.script({index})",
             f"if s == {RUNNING}:",
             f"    m[{slot}] = 1",
             "else:",
             f"    {gen.clear(slot)}")
    return Compiled(tick, halt, slot, lines=lines)


@dataclass(frozen=True)
class ScriptedExecutable:
    tree: Node
    leaves: tuple[Node, ...]
    initial_memory: Memory
    root: Compiled
    layout: MemoryLayout
    entry: Callable  # generated: (memory, context) -> (Status, memory')

    def tick(self, memory: Memory, script: Script, log: list | None = None
             ) -> tuple[Status, Memory]:
        return self.entry(memory, _Context(script, log))

    def halt(self, memory: Memory, log: list | None = None) -> Memory:
        """Halt the whole tree (BehaviorTree.CPP's haltTree)."""
        root, layout = self.root, self.layout
        if root.slot is not None and root.halt is not None and \
                layout.read(memory, root.slot) & 1:
            m = layout.thaw(memory)
            root.halt(m, _Context(_no_script, log))
            memory = layout.freeze(m)
        return memory


def _no_script(index: int) -> int:
    raise AssertionError("halting ticks no leaf")


def compile_scripted(tree: Node, dense: bool | None = None,
                     lazy_nodes: int | None = None) -> ScriptedExecutable:
    """`dense` chooses the memory layout (default: by tree size; see `codegen`);
    subtrees of `lazy_nodes` nodes or more are compiled when first ticked."""
    binding = _ScriptedBinding()
    program = compile_program(tree, binding, dense, lazy_nodes=lazy_nodes)
    return ScriptedExecutable(tree, tuple(binding.leaves), program.initial_memory,
                              program.root, program.layout, program.status_entry)
