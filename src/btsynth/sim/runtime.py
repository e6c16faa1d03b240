"""`btsynth run`: a tree ticked by BehaviorTree.CPP at a fixed rate, its leaves bound to skills.

The leaves call a `skills.Binding` (the symbolic world, or a user's skills module). The tree
file is never rewritten: BehaviorTree.CPP gets the text `btcpp.btcpp_xml` derives from it
(the same control structure and node names, each leaf registered under an ID of its own,
`btcpp.leaf_id`, because Python nodes have no ports), and every leaf's port values, read
from the file, are passed to its skill or predicate as arguments.

The runtime monitor compares, after each tick, what the condition functions report with
what the spec predicts, and reports each difference as a `Drift`:
- `effect_not_observed`: an action returned SUCCESS in this tick but one of its effects
  does not hold (or a delete effect still holds) after the tick;
- `precondition_lost`: a running action's precondition no longer holds (once per atom and
  run of the action).
"""

from __future__ import annotations

import signal
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass

from btsynth.bt.nodes import Category, Node
from btsynth.domain.model import EQUALITY, Atom, Predicate, Skill
from btsynth.errors import InputError, SkillError, ToolError
from btsynth.sim.btcpp import btcpp_xml, leaf_id
from btsynth.sim.skills import FAILURE, RUNNING, STATUSES, SUCCESS, Binding
from btsynth.task.ground import GroundSkill, GroundTask

EFFECT_NOT_OBSERVED = "effect_not_observed"
PRECONDITION_LOST = "precondition_lost"
STOP_CHECK_SECONDS = 0.05  # while waiting for the next tick, how often a stop is looked for


@dataclass(frozen=True)
class Drift:
    """The world the condition functions report differs from the spec's prediction."""

    tick: int
    kind: str  # EFFECT_NOT_OBSERVED | PRECONDITION_LOST
    skill: str  # the ground skill, e.g. "MoveTo(origin, goal)"
    atom: str
    expected: bool  # the atom's value the spec predicts

    def to_json(self) -> dict:
        return {"tick": self.tick, "drift": self.kind, "skill": self.skill,
                "atom": self.atom, "expected": self.expected, "observed": not self.expected}


@dataclass(frozen=True)
class RunOutcome:
    status: str  # the root's last status: SUCCESS, FAILURE or RUNNING
    ticks: int
    interrupted: bool  # stopped from outside (Ctrl-C) before the root completed
    goal_observed: bool  # the goal holds as the condition functions report it, at the end
    drifts: tuple[Drift, ...]


@dataclass(frozen=True)
class RunOptions:
    rate: float = 10.0  # ticks per second
    max_ticks: int | None = None  # None: until the root completes
    groot_port: int | None = None  # a Groot2Publisher on this port
    btlog: str | None = None  # a Groot2 replay file
    inputs: tuple[str, ...] = ()  # files the replay file must not overwrite


@dataclass(frozen=True)
class _ConditionLeaf:
    predicate: Predicate
    args: tuple[str, ...]


@dataclass(frozen=True)
class _ActionLeaf:
    skill: Skill
    args: tuple[str, ...]
    ground: GroundSkill | None  # None: not a ground skill of the task

    @property
    def name(self) -> str:
        return f"{self.skill.name}({', '.join(self.args)})" if self.args else self.skill.name


def _leaf(task: GroundTask, node: Node) -> _ConditionLeaf | _ActionLeaf:
    spec = task.spec
    if node.category is Category.CONDITION:
        for predicate in spec.predicates:
            if predicate.node_id == node.kind:
                return _ConditionLeaf(predicate, _ports(node, predicate.parameters))
    for skill in spec.skills:
        if skill.node_id == node.kind:
            args = _ports(node, skill.parameters)
            return _ActionLeaf(skill, args, task.skill(skill.name, args))
    raise InputError(f"node {node.kind} is neither a condition nor an action of domain "
                     f"{spec.domain}")


def _ports(node: Node, parameters) -> tuple[str, ...]:
    values = tuple(node.port(p.name) for p in parameters)
    if any(v is None for v in values):
        raise InputError(f"node {node.kind} needs ports "
                         f"({', '.join(p.name for p in parameters)})")
    return tuple(v for v in values if v is not None)


def needed(task: GroundTask, tree: Node) -> tuple[tuple[Predicate, ...], tuple[Skill, ...]]:
    """The predicates a run asks the binding about (the tree's conditions, the fluents the
    monitor watches, the goal) and the skills of its action nodes, in spec order."""
    leaves = [_leaf(task, n) for n in btcpp_xml(tree)[1]]
    names = {leaf.predicate.name for leaf in leaves if isinstance(leaf, _ConditionLeaf)}
    skills = {leaf.skill.name for leaf in leaves if isinstance(leaf, _ActionLeaf)}
    for leaf in leaves:
        if isinstance(leaf, _ActionLeaf) and leaf.ground is not None:
            g = leaf.ground
            names |= {a.predicate for a in _atoms(task, g.pre_pos | g.pre_neg | g.add |
                                                  g.delete)}
    names |= {lit.atom.predicate for lit in task.spec.goal if lit.atom.predicate != EQUALITY}
    return (tuple(p for p in task.spec.predicates if p.name in names),
            tuple(s for s in task.spec.skills if s.name in skills))


def _atoms(task: GroundTask, mask: int) -> tuple[Atom, ...]:
    return tuple(a for i, a in enumerate(task.atoms) if mask >> i & 1)


class _Runner:
    """One run: the leaf callbacks, the monitor, and the first error a skill caused."""

    def __init__(self, bt, task: GroundTask, binding: Binding, tree: Node):
        self.bt = bt
        self.task = task
        self.binding = binding
        self.tick_number = 0
        self.error: SkillError | None = None
        self.to_cpp = {RUNNING: bt.NodeStatus.RUNNING, SUCCESS: bt.NodeStatus.SUCCESS,
                       FAILURE: bt.NodeStatus.FAILURE}
        self.xml, nodes = btcpp_xml(tree)
        self.ids = tuple(leaf_id(node, i) for i, node in enumerate(nodes))
        self.leaves = tuple(_leaf(task, n) for n in nodes)
        self.functions = {p.name: binding.condition(p) for p in needed(task, tree)[0]}
        self.instances: dict[int, object] = {}
        for index, leaf in enumerate(self.leaves):
            if isinstance(leaf, _ActionLeaf):
                self.instances[index] = self._instantiate(leaf)
        self.completed: list[int] = []  # action leaves that returned SUCCESS this tick
        self.running: dict[int, set[Atom]] = {}  # running action leaf -> preconditions lost

    def _instantiate(self, leaf: _ActionLeaf) -> object:
        cls = self.binding.skill(leaf.skill)
        try:
            return cls()
        except Exception as error:
            raise InputError(f"skill {leaf.skill.name}: {cls.__name__}() raised "
                             f"{type(error).__name__}: {error}", self.binding.origin) from None

    def factory(self):
        factory = self.bt.BehaviorTreeFactory()
        for index, leaf in enumerate(self.leaves):
            if isinstance(leaf, _ConditionLeaf):
                factory.register_simple_condition(self.ids[index], self._condition(leaf))
            else:
                factory.register_simple_stateful_action(self.ids[index],
                                                        *self._action(index, leaf))
        return factory

    # ------------------------------------------------------------ calling the binding

    def _fail(self, what: str, problem: str) -> None:
        if self.error is None:
            self.error = SkillError(f"tick {self.tick_number}: {what} {problem}")

    def observe(self, atom: Atom) -> bool | None:
        """The atom as its predicate function reports it (None after an error)."""
        what = f"predicate {atom}"
        if self.error is not None:
            return None
        try:
            value = self.functions[atom.predicate](*atom.args)
        except Exception as error:
            self._fail(what, f"raised {type(error).__name__}: {error}")
            return None
        if not isinstance(value, bool):
            self._fail(what, f"returned {value!r}; expected True or False")
            return None
        return value

    def _call_skill(self, index: int, method: str) -> str:
        leaf = self.leaves[index]
        assert isinstance(leaf, _ActionLeaf)
        what = f"skill {leaf.name}: {method}()"
        if self.error is not None:
            return FAILURE
        try:
            value = getattr(self.instances[index], method)(*leaf.args)
        except Exception as error:
            self._fail(what, f"raised {type(error).__name__}: {error}")
            return FAILURE
        if value not in STATUSES:
            self._fail(what, f"returned {value!r}; expected one of {', '.join(STATUSES)}")
            return FAILURE
        return str(value)

    def _condition(self, leaf: _ConditionLeaf):
        atom = Atom(leaf.predicate.name, leaf.args)

        def tick(node):
            return self.bt.NodeStatus.SUCCESS if self.observe(atom) else \
                self.bt.NodeStatus.FAILURE
        return tick

    def _action(self, index: int, leaf: _ActionLeaf):
        def after(status: str):
            if status == RUNNING:
                self.running.setdefault(index, set())
            else:
                self.running.pop(index, None)
                if status == SUCCESS:
                    self.completed.append(index)
            return self.to_cpp[status]

        def on_start(node):
            return after(self._call_skill(index, "start"))

        def on_running(node):
            return after(self._call_skill(index, "running"))

        def on_halted(node):
            self.running.pop(index, None)
            try:
                self.instances[index].halt(*leaf.args)  # type: ignore[attr-defined]
            except Exception as error:
                self._fail(f"skill {leaf.name}: halt()",
                           f"raised {type(error).__name__}: {error}")
        return on_start, on_running, on_halted

    # ------------------------------------------------------------ the monitor

    def drifts(self) -> list[Drift]:
        """What this tick's observations contradict in the spec's prediction."""
        tick, found = self.tick_number, []
        predicted: dict[Atom, tuple[bool, str]] = {}
        for index in self.completed:
            leaf = self.leaves[index]
            assert isinstance(leaf, _ActionLeaf)
            if leaf.ground is not None:
                for atom in _atoms(self.task, leaf.ground.delete):
                    predicted[atom] = (False, leaf.name)
                for atom in _atoms(self.task, leaf.ground.add):
                    predicted[atom] = (True, leaf.name)
        self.completed = []
        for atom, (expected, skill) in predicted.items():
            if self.observe(atom) is (not expected):
                found.append(Drift(tick, EFFECT_NOT_OBSERVED, skill, str(atom), expected))
        for index in sorted(self.running):
            leaf = self.leaves[index]
            assert isinstance(leaf, _ActionLeaf)
            if leaf.ground is None:
                continue
            lost = self.running[index]
            for mask, expected in ((leaf.ground.pre_pos, True), (leaf.ground.pre_neg, False)):
                for atom in _atoms(self.task, mask):
                    if atom not in lost and self.observe(atom) is (not expected):
                        lost.add(atom)
                        found.append(Drift(tick, PRECONDITION_LOST, leaf.name, str(atom),
                                           expected))
        return found

    def goal_observed(self) -> bool:
        for literal in self.task.spec.goal:
            atom = literal.atom
            if atom.predicate == EQUALITY:
                holds = atom.args[0] == atom.args[1]
            else:
                value = self.observe(atom)
                if value is None:
                    return False
                holds = value
            if holds != literal.positive:
                return False
        return True


def run_tree(tree: Node, task: GroundTask, binding: Binding, options: RunOptions = RunOptions(),
             on_drift: Callable[[Drift], None] = lambda drift: None,
             stop: Callable[[], bool] = lambda: False,
             on_ready: Callable[[], None] = lambda: None) -> RunOutcome:
    """Tick `tree` in BehaviorTree.CPP at `options.rate` until the root completes, the tick
    limit is reached or `stop()` says so; then halt it (running skills get their halt call)
    and close the Groot2 publisher and replay file. InputError before the first tick if the
    binding does not fit; SkillError (after halting) when a skill raised during the run."""
    try:
        import behaviortreepy as bt
    except ImportError as error:  # pragma: no cover - installed with btsynth's run extra
        raise ToolError(f"running a tree needs the behaviortreepy package: {error}") from None
    if not options.rate > 0:
        raise InputError(f"the tick rate must be greater than 0 Hz; found {options.rate}")
    runner = _Runner(bt, task, binding, tree)
    factory = runner.factory()
    try:
        cpp_tree = factory.create_tree_from_text(runner.xml)
    except RuntimeError as error:
        raise ToolError(f"BehaviorTree.CPP refused the tree: {error}") from None
    publisher = _publisher(bt, cpp_tree, options.groot_port)
    recorder = None
    if options.btlog is not None:
        from btsynth.sim.btlog import BtlogRecorder

        recorder = BtlogRecorder(bt, cpp_tree, options.btlog, options.inputs)
    drifts: list[Drift] = []
    status, interrupted = RUNNING, False
    try:
        on_ready()
        period = 1.0 / options.rate
        while options.max_ticks is None or runner.tick_number < options.max_ticks:
            if stop():
                interrupted = True
                break
            began = time.monotonic()
            runner.tick_number += 1
            status = cpp_tree.tick_exactly_once().name
            if runner.error is None:
                for drift in runner.drifts():
                    drifts.append(drift)
                    on_drift(drift)
            if runner.error is not None or status != RUNNING:
                break
            binding.after_tick(status)
            interrupted = _wait_until(began + period, stop)
            if interrupted:
                break
        cpp_tree.halt_tree()
        goal = runner.error is None and runner.goal_observed()
    except BaseException:
        if recorder is not None:
            recorder.discard()
        raise
    finally:
        del publisher
    if recorder is not None:
        recorder.finish(ticked=runner.tick_number > 0)
    if runner.error is not None:
        raise runner.error
    return RunOutcome(status, runner.tick_number, interrupted, goal, tuple(drifts))


def _publisher(bt, cpp_tree, port: int | None):
    if port is None:
        return None
    try:
        return bt.Groot2Publisher(cpp_tree, port)
    except RuntimeError as error:
        raise ToolError(f"cannot publish the tree for Groot2 on port {port}: "
                        f"{error}") from None


def _wait_until(deadline: float, stop: Callable[[], bool]) -> bool:
    """Sleep until `deadline`; True if `stop()` said to stop meanwhile."""
    while True:
        if stop():
            return True
        left = deadline - time.monotonic()
        if left <= 0:
            return False
        time.sleep(min(left, STOP_CHECK_SECONDS))


@dataclass
class StopFlag:
    """Set by the first Ctrl-C during a run (a second one interrupts at once)."""

    requested: bool = False

    def __call__(self) -> bool:
        return self.requested


@contextmanager
def stop_on_interrupt() -> Iterator[StopFlag]:
    """While in the block, the first SIGINT sets the flag instead of raising
    KeyboardInterrupt, so the run stops between two ticks and halts the tree."""
    flag = StopFlag()
    previous = signal.getsignal(signal.SIGINT)

    def handler(signum, frame) -> None:
        flag.requested = True
        signal.signal(signal.SIGINT, previous)

    signal.signal(signal.SIGINT, handler)
    try:
        yield flag
    finally:
        signal.signal(signal.SIGINT, previous)
