"""BehaviorTree.CPP (through `behaviortreepy`) ticking our trees in the symbolic world.

BehaviorTree.CPP's control nodes, decorators and Parallel do the ticking; our Python
callbacks implement the leaves with the world model of docs/design.md §5 (conditions read the world
state; an action of duration d returns RUNNING on d ticks and completes on the next, failing
with no effect when its preconditions do not hold at start or at completion; a halted action
loses its progress). `behaviortreepy` registers Python nodes without ports, so the tree is
re-emitted for BehaviorTree.CPP with one registered node ID per leaf (`<kind>_<i>`, e.g.
`MoveTo_6`, bound to the ground atom or skill that leaf stands for; Groot2 shows it with the
file's node name) and SubTrees inlined; the control structure is exactly the one of the tree
file.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

from btsynth.bt.nodes import BUILTINS, Category, Node, Status
from btsynth.common import Event
from btsynth.domain.model import Atom, Spec
from btsynth.errors import InputError, ToolError
from btsynth.sim.outcomes import EVENT_WORDS, Draw, Probabilities, outcome_names, outcome_weights
from btsynth.task.ground import GroundSkill, GroundTask
from btsynth.task.regime import Regime


@dataclass(frozen=True)
class ConditionLeaf:
    atom: Atom


@dataclass(frozen=True)
class ActionLeaf:
    name: str  # ground skill name, e.g. "MoveTo(origin, goal)"
    skill: GroundSkill | None  # None: no such ground skill (it can never run)
    duration: int
    outcomes: tuple[str, ...]
    weights: tuple[float, ...]


def _args(parameters, node: Node, what: str) -> tuple[str, ...]:
    values = []
    for p in parameters:
        value = node.port(p.name)
        if value is None:
            raise InputError(f"{what} node {node.kind} needs port {p.name!r}; found ports "
                             f"{', '.join(k for k, _ in node.ports) or 'none'}")
        values.append(value)
    return tuple(values)


def resolve_leaf(spec: Spec, task: GroundTask, node: Node, regime: Regime,
                 probabilities: Probabilities):
    """What a domain leaf stands for: a ConditionLeaf or an ActionLeaf."""
    if node.category == Category.CONDITION:
        for predicate in spec.predicates:
            if predicate.node_id == node.kind:
                return ConditionLeaf(Atom(predicate.name, _args(predicate.parameters, node,
                                                                "condition")))
    if node.category == Category.ACTION:
        for skill in spec.skills:
            if skill.node_id == node.kind:
                args = _args(skill.parameters, node, "action")
                ground_skill = task.skill(skill.name, args)
                names = outcome_names(ground_skill, regime.failures)
                name = f"{skill.name}({', '.join(args)})" if args else skill.name
                duration = ground_skill.duration if ground_skill else skill.duration
                return ActionLeaf(name, ground_skill, duration, names,
                                  outcome_weights(ground_skill, names, probabilities))
    raise InputError(f"node {node.kind} is neither a condition nor an action of domain "
                     f"{spec.domain}")


def _collect(node: Node, leaves: list[Node]) -> None:
    if node.kind not in BUILTINS and node.is_leaf:
        leaves.append(node)
    for child in node.children:
        _collect(child, leaves)


def leaf_id(node: Node, index: int) -> str:
    """The node ID BehaviorTree.CPP knows domain leaf `index` (pre-order) by."""
    return f"{node.kind}_{index}"


def btcpp_xml(tree: Node) -> tuple[str, tuple[Node, ...]]:
    """The tree as BehaviorTree.CPP XML with domain leaf i renamed `leaf_id(leaf, i)`
    (pre-order), and the leaves in that order."""
    leaves: list[Node] = []
    _collect(tree, leaves)
    counter = iter(range(len(leaves)))
    out: list[str] = []

    def emit(node: Node, level: int) -> None:
        if node.kind == "SubTree":
            for child in node.children:
                emit(child, level)
            return
        pad = "  " * level
        if node.kind in BUILTINS:
            attributes = "".join(f" {k}={quoteattr(v)}" for k, v in node.ports)
            tag = node.kind
        else:
            attributes = ""
            tag = leaf_id(node, next(counter))
        if node.name:
            attributes += f" name={quoteattr(node.name)}"
        if not node.children:
            out.append(f"{pad}<{tag}{attributes}/>")
            return
        out.append(f"{pad}<{tag}{attributes}>")
        for child in node.children:
            emit(child, level + 1)
        out.append(f"{pad}</{tag}>")

    emit(tree, 2)
    body = "\n".join(out)
    text = ('<root BTCPP_format="4" main_tree_to_execute="Main">\n'
            f'  <BehaviorTree ID="Main">\n{body}\n  </BehaviorTree>\n</root>\n')
    return text, tuple(leaves)


def _no_draw(weights: Sequence[float]) -> int:
    raise RuntimeError("an outcome was drawn outside a tick")


class _World:
    """The mutable world of one BehaviorTree.CPP run, seen by the leaf callbacks."""

    def __init__(self, task: GroundTask):
        self.task = task
        self.state = task.initial
        self.draw: Draw = _no_draw  # set by each tick
        self.events: list[str] = []
        self.progress: dict[int, int] = {}  # leaf index -> ticks spent RUNNING so far


class BtcppEngine:
    """Simulation engine backed by BehaviorTree.CPP."""

    name = "btcpp"

    def __init__(self, tree: Node, task: GroundTask, regime: Regime,
                 probabilities: Probabilities = Probabilities()):
        try:
            import behaviortreepy
        except ImportError as error:  # pragma: no cover - the package is a test dependency
            raise ToolError(f"`engine` btcpp needs the behaviortreepy package: {error}") from error
        self.bt = behaviortreepy
        self.task = task
        self.xml, nodes = btcpp_xml(tree)
        self.ids = tuple(leaf_id(node, i) for i, node in enumerate(nodes))
        self.leaves = tuple(resolve_leaf(task.spec, task, n, regime, probabilities)
                            for n in nodes)

    def session(self) -> _BtcppSession:
        return _BtcppSession(self)


class _BtcppSession:
    def __init__(self, engine: BtcppEngine):
        bt = engine.bt
        self.bt = bt
        self.world = _World(engine.task)
        self.leaves = engine.leaves
        factory = bt.BehaviorTreeFactory()
        for i, leaf in enumerate(engine.leaves):
            if isinstance(leaf, ConditionLeaf):
                factory.register_simple_condition(engine.ids[i], self._condition(leaf))
            else:
                start, running, halted = self._action(i, leaf)
                factory.register_simple_stateful_action(engine.ids[i], start, running, halted)
        try:
            self.tree = factory.create_tree_from_text(engine.xml)
        except RuntimeError as error:
            raise ToolError(f"BehaviorTree.CPP refused the tree: {error}") from error
        self.running: dict[int, str] = {}

    def _condition(self, leaf: ConditionLeaf):
        bt, world = self.bt, self.world

        def tick(node):
            holds = world.task.holds(leaf.atom, world.state)
            return bt.NodeStatus.SUCCESS if holds else bt.NodeStatus.FAILURE
        return tick

    def _action(self, index: int, leaf: ActionLeaf):
        bt, world = self.bt, self.world
        session = self

        def ready() -> bool:
            return leaf.skill is not None and leaf.skill.applicable(world.state)

        def complete():
            session.running.pop(index, None)
            world.progress.pop(index, None)
            skill = leaf.skill
            if skill is None or not skill.applicable(world.state):
                world.events.append(f"{leaf.name}: {EVENT_WORDS[Event.FAIL_COMPLETE]}")
                return bt.NodeStatus.FAILURE
            k = world.draw(leaf.weights) if len(leaf.outcomes) > 1 else 0
            world.events.append(f"{leaf.name}: {leaf.outcomes[k]}")
            if k == 0:
                world.state = skill.apply(world.state)
                return bt.NodeStatus.SUCCESS
            failure = skill.failures[k - 1] if k - 1 < len(skill.failures) else None
            if failure is not None:
                world.state = failure.apply(world.state)
            return bt.NodeStatus.FAILURE

        def on_start(node):
            if not ready():
                world.events.append(f"{leaf.name}: {EVENT_WORDS[Event.FAIL_START]}")
                return bt.NodeStatus.FAILURE
            world.events.append(f"{leaf.name}: {EVENT_WORDS[Event.START]}")
            if leaf.duration == 0:
                return complete()
            world.progress[index] = 1
            session.running[index] = leaf.name
            return bt.NodeStatus.RUNNING

        def on_running(node):
            if world.progress[index] < leaf.duration:
                world.progress[index] += 1
                return bt.NodeStatus.RUNNING
            return complete()

        def on_halted(node):
            world.events.append(f"{leaf.name}: {EVENT_WORDS[Event.HALT]}")
            world.progress.pop(index, None)
            session.running.pop(index, None)
        return on_start, on_running, on_halted

    def tick(self, world_state: int, draw: Draw):
        world = self.world
        world.state, world.draw, world.events = world_state, draw, []
        status = self.tree.tick_exactly_once()
        result = {self.bt.NodeStatus.RUNNING: Status.RUNNING,
                  self.bt.NodeStatus.SUCCESS: Status.SUCCESS,
                  self.bt.NodeStatus.FAILURE: Status.FAILURE}.get(status)
        if result is None:
            raise ToolError(f"BehaviorTree.CPP returned {status} from the root")
        return result, world.state, tuple(world.events), tuple(sorted(self.running.values()))

    def halt(self) -> None:
        self.tree.halt_tree()
