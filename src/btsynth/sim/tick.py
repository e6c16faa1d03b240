"""The world-model binding of the tick engine (docs/design.md §5) against a GroundTask.

    exe = compile_tree(tree, task, failures="declared")
    status, world, memory = exe.tick(world, exe.initial_memory, choose, log)

Conditions test bits of the world state; actions start, run for their duration and complete
with one of their outcomes, chosen by `choose(action_index, n_outcomes)` (called only when an
action completes with more than one possible outcome). Control semantics are in `control`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from btsynth.bt.codegen import Generator, Memory, MemoryLayout
from btsynth.bt.control import (
    FAILURE,
    NEVER_TEST,
    RUNNING,
    SUCCESS,
    Compiled,
    Test,
    compile_program,
    leaf_halt,
    test_node,
)
from btsynth.bt.nodes import Category, Node, Status
from btsynth.common import NO_EFFECT_OUTCOME, SUCCESS_OUTCOME, Event, Failures
from btsynth.domain.model import Atom
from btsynth.errors import InputError
from btsynth.task.ground import GroundSkill, GroundTask
from btsynth.task.regime import FAILURES

STATUS = (Status.IDLE, Status.RUNNING, Status.SUCCESS, Status.FAILURE)
# the log's words (`btsynth.common.Event`) as plain strings, looked up once: the tick is hot
_START, _RUNNING, _COMPLETE, _FAIL_START, _FAIL_COMPLETE = (
    e.value for e in (Event.START, Event.RUNNING, Event.COMPLETE, Event.FAIL_START,
                      Event.FAIL_COMPLETE))

Choose = Callable[[int, int], int]
# what registering an action gives its compilation: (index, slot, ground skill, outcomes)
_Registered = tuple[int, int, "GroundSkill | None", tuple]


@dataclass(frozen=True)
class ActionInfo:
    index: int
    node: Node
    skill: GroundSkill | None  # None: the ground skill does not exist (pruned): always fails
    outcomes: tuple[str, ...]  # outcome 0 is "success"
    slot: int = -1  # memory slot of this action


class _Context:
    """Mutable state of one tick call (never shared between calls). `reads` collects the
    world bits the tick depended on: those its tests looked at and its effects wrote."""

    __slots__ = ("world", "choose", "log", "reads")

    def __init__(self, world: int, choose: Choose, log: list | None):
        self.world = world
        self.choose = choose
        self.log = log
        self.reads = 0


def _outcome_effects(skill: GroundSkill, failures: str) -> tuple[tuple[str, int, int, int], ...]:
    """(name, add, delete, status) per outcome, success first."""
    effects = [(SUCCESS_OUTCOME, skill.add, skill.delete, SUCCESS)]
    if failures != Failures.NONE:
        effects += [(f.name, f.add, f.delete, FAILURE) for f in skill.failures]
    if failures == Failures.ANY:
        effects.append((NO_EFFECT_OUTCOME, 0, 0, FAILURE))
    return tuple(effects)


def _args(node: Node, parameters, what: str, source: str | None) -> tuple[str, ...]:
    expected = tuple(p.name for p in parameters)
    given = tuple(k for k, _ in node.ports)
    if given != expected:
        raise InputError(f"node {node.kind} ({what}) needs ports ({', '.join(expected)}) "
                         f"in this order, found ({', '.join(given)})", source, node.line)
    return tuple(v for _, v in node.ports)


class _WorldBinding:
    def __init__(self, task: GroundTask, failures: str, source: str | None):
        spec = task.spec
        self.task = task
        self.failures = failures
        self.source = source
        self.predicates = {p.node_id: p for p in spec.predicates}
        self.skills = {s.node_id: s for s in spec.skills}
        self.objects = {o.name for o in spec.objects}
        self.actions: list[ActionInfo] = []
        # (kind, ports) -> what checking it against the domain gave
        self.checked_conditions: dict[tuple, Test] = {}
        self.checked_actions: dict[tuple, tuple[GroundSkill | None, tuple]] = {}
        self.tests: dict[Test, Compiled] = {}

    def _check_objects(self, node: Node, args: tuple[str, ...]) -> None:
        for value in args:
            if value not in self.objects:
                raise InputError(f"node {node.kind} {node.name or ''}: {value!r} is not an "
                                 f"object of domain {self.task.spec.domain}", self.source,
                                 node.line)

    def register(self, node: Node, slot: int | None) -> Test | _Registered:
        """A condition's world test; for an action, its ActionInfo is recorded and its
        (index, slot, ground skill, outcome effects) returned. Each distinct (kind, ports)
        is checked against the domain once."""
        key = (node.kind, node.ports)
        if slot is None:
            test = self.checked_conditions.get(key)
            if test is None:
                test = self.checked_conditions[key] = self.condition(node)
            return test
        known = self.checked_actions.get(key)
        if known is None:
            known = self.checked_actions[key] = self.action(node)
        ground, outcomes = known
        index = len(self.actions)
        names = tuple(o[0] for o in outcomes) if ground is not None else (SUCCESS_OUTCOME,)
        self.actions.append(ActionInfo(index, node, ground, names, slot))
        return index, slot, ground, outcomes

    def leaf(self, node: Node, registered, gen: Generator) -> Compiled:
        if node.category is Category.CONDITION:
            test = self.tests.get(registered)
            if test is None:  # conditions hold no state: one compiled test per test
                test = self.tests[registered] = test_node(registered)
            return test
        index, slot, ground, outcomes = registered
        if ground is None:
            return _never_starts(index, slot)
        return _ground_action(index, slot, ground, outcomes, gen)

    def condition(self, node: Node) -> Test:
        predicate = self.predicates.get(node.kind)
        if predicate is None:
            raise InputError(f"condition {node.kind} is not a predicate node of domain "
                             f"{self.task.spec.domain}", self.source, node.line)
        args = _args(node, predicate.parameters, f"predicate {predicate.name}", self.source)
        self._check_objects(node, args)
        bit = self.task.bit(Atom(predicate.name, args))
        if bit is True or bit is False:
            return (0, 0) if bit else NEVER_TEST
        return (bit, 0)

    def action(self, node: Node) -> tuple[GroundSkill | None, tuple]:
        skill = self.skills.get(node.kind)
        if skill is None:
            raise InputError(f"action {node.kind} is not a skill node of domain "
                             f"{self.task.spec.domain}", self.source, node.line)
        args = _args(node, skill.parameters, f"skill {skill.name}", self.source)
        self._check_objects(node, args)
        ground = self.task.skill(skill.name, args)
        if ground is None:
            return None, ()
        return ground, _outcome_effects(ground, self.failures)


def _never_starts(index: int, slot: int) -> Compiled:
    """An action whose ground skill does not exist: it fails at start, never RUNNING (so
    it is never halted; it keeps its slot only for a uniform numbering)."""
    def tick(m, c: _Context) -> int:
        if c.log is not None:
            c.log.append((_FAIL_START, index))
        return FAILURE
    return Compiled(tick, None, slot)


def _ground_action(index: int, slot: int, skill: GroundSkill, outcomes,
                   gen: Generator) -> Compiled:
    """An action of duration d: its slot is (progress << 1) | 1 while RUNNING, where
    progress counts the ticks it returned RUNNING; it completes on the tick after d of
    them (d = 0: on the tick that starts it). `dense`: the memory layout (reads, resets)."""
    pre_pos, pre_neg, duration = skill.pre_pos, skill.pre_neg, skill.duration
    pre_mask = pre_pos | pre_neg
    n_outcomes = len(outcomes)
    single = outcomes[0]
    written = tuple(add | delete for _, add, delete, _ in outcomes)
    dense = gen.dense

    def complete(c: _Context) -> int:
        world = c.world
        c.reads |= pre_mask
        if world & pre_pos != pre_pos or world & pre_neg:
            if c.log is not None:
                c.log.append((_FAIL_COMPLETE, index))
            return FAILURE
        k = c.choose(index, n_outcomes) if n_outcomes > 1 else 0
        _, add, delete, status = outcomes[k] if n_outcomes > 1 else single
        c.world = (world & ~delete) | add
        c.reads |= written[k]
        if c.log is not None:
            c.log.append((_COMPLETE, index, k))
        return status

    def tick(m, c: _Context) -> int:
        v = m[slot] if dense else m.get(slot, 0)
        if not v:
            world = c.world
            c.reads |= pre_mask
            if world & pre_pos != pre_pos or world & pre_neg:
                if c.log is not None:
                    c.log.append((_FAIL_START, index))
                return FAILURE
            if c.log is not None:
                c.log.append((_START, index))
            if duration <= 0:
                return complete(c)
            m[slot] = 3  # progress 1, RUNNING
            return RUNNING
        if v >> 1 < duration:
            m[slot] = v + 2  # one more tick of progress, still RUNNING
            if c.log is not None:
                c.log.append((_RUNNING, index))
            return RUNNING
        if dense:
            m[slot] = 0
        else:
            m.pop(slot, None)
        return complete(c)

    halt = leaf_halt(slot, index, dense)
    return Compiled(tick, halt, slot)


@dataclass(frozen=True)
class Executable:
    """A tree compiled against a ground task; `tick` is pure (memory in, memory out).

    A memory is a hashable, canonical tuple (`codegen.MemoryLayout`; fresh:
    `initial_memory`); read it through `running_actions` and `progress`.
    """

    tree: Node
    task: GroundTask
    failures: str
    actions: tuple[ActionInfo, ...]
    initial_memory: Memory
    root: Compiled
    slots: int  # memory slots of the tree
    layout: MemoryLayout
    entry: Callable  # generated: (memory, context) -> (status, memory')
    status_entry: Callable  # the same, with the status as a `Status`

    def tick(self, world: int, memory: Memory, choose: Choose,
             log: list | None = None) -> tuple[Status, int, Memory]:
        c = _Context(world, choose, log)
        status, memory = self.status_entry(memory, c)
        return status, c.world, memory

    def tick_raw(self, world: int, memory: Memory, choose: Choose,
                 log: list | None = None) -> tuple[int, int, Memory]:
        """`tick` with the root status as a plain int (1 RUNNING, 2 SUCCESS, 3 FAILURE)."""
        c = _Context(world, choose, log)
        status, memory = self.entry(memory, c)
        return status, c.world, memory

    def tick_reads(self, world: int, memory: Memory, choose: Choose
                   ) -> tuple[int, int, Memory, int]:
        """`tick_raw` that also returns the world bits the tick depended on: the bits its
        tests looked at and its effects wrote. From any world that agrees with `world` on
        them, the same tick (same choices) takes the same path, gives the same status and
        memory, and changes the same bits: its new world is that world ^ (world ^ world')."""
        c = _Context(world, choose, None)
        status, memory = self.entry(memory, c)
        return status, c.world, memory, c.reads

    def running_actions(self, memory: Memory) -> tuple[int, ...]:
        read = self.layout.read
        return tuple(a.index for a in self.actions if read(memory, a.slot) & 1)

    def progress(self, memory: Memory, action_index: int) -> int:
        """Ticks the action has returned RUNNING since it started (0: not running)."""
        return self.layout.read(memory, self.actions[action_index].slot) >> 1

    def halt(self, world: int, memory: Memory, log: list | None = None
             ) -> tuple[int, Memory]:
        """Halt the whole tree (BehaviorTree.CPP's haltTree)."""
        c = _Context(world, _no_choice, log)
        root, layout = self.root, self.layout
        if root.slot is not None and root.halt is not None and \
                layout.read(memory, root.slot) & 1:
            m = layout.thaw(memory)
            root.halt(m, c)
            memory = layout.freeze(m)
        return c.world, memory


def _no_choice(index: int, n: int) -> int:
    raise AssertionError("halting never completes an action")


def compile_tree(tree: Node, task: GroundTask, failures: str = Failures.DECLARED,
                 source: str | None = None, *, dense: bool | None = None,
                 deadline: float | None = None, lazy_nodes: int | None = None) -> Executable:
    """Compile `tree` for ticking in `task`'s world (docs/design.md §5).

    InputError if a leaf is not a predicate/skill node of the spec, its ports are wrong,
    or a port value is not an object; `source` names the tree file in such messages.
    `dense` chooses the memory layout (default: by tree size; both behave the same).
    Every leaf is checked at once; subtrees of `lazy_nodes` nodes or more are compiled
    when first ticked (`control.compile_program`).
    """
    if failures not in FAILURES:
        raise InputError(f"failures must be one of {', '.join(FAILURES)}, "
                         f"found {failures!r}")
    binding = _WorldBinding(task, failures, source)
    try:
        program = compile_program(tree, binding, dense, deadline, lazy_nodes)
    except InputError as error:
        if error.file is None and source is not None:
            raise InputError(error.message, source) from None
        raise
    return Executable(tree, task, failures, tuple(binding.actions), program.initial_memory,
                      program.root, program.slots, program.layout, program.entry,
                      program.status_entry)
