"""The control nodes and decorators against their tick-expectation tables
(`tests.support.node_tables`), in our tick engine (both memory layouts) and in
BehaviorTree.CPP: both engines are held to the same rows."""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass, replace

import pytest

from btsynth.bt.nodes import BUILTINS, Category, Node, Status
from btsynth.bt.randtree import ACTION_KIND, CONDITION_KIND
from btsynth.bt.scripted import compile_scripted
from btsynth.common import Event
from btsynth.domain.model import Atom, ObjectDecl, Predicate, Spec
from btsynth.sim.tick import compile_tree
from btsynth.task.ground import GroundTask
from tests.support.node_tables import LETTERS, NOT_TICKED, TABLES, F, Row, S, Table

# --------------------------------------------------------------------------- the engines

@dataclass
class Tick:
    """What one tick did: the root's status, each leaf's returns (a column), the leaves
    halted, and every leaf event in order (the engines' logs, for the cross-check)."""

    status: Status
    columns: str
    halted: tuple[int, ...]
    events: tuple[tuple[str, int], ...]


class Feed:
    """Each leaf's returns for the current tick, taken call by call; a leaf ticked more
    often than its column says gets FAILURE and shows as `!` in the observed column."""

    def __init__(self, leaves: int):
        self.queues: list[list[Status]] = [[] for _ in range(leaves)]
        self.returned: list[str] = [""] * leaves
        self.events: list[tuple[str, int]] = []

    def load(self, row: Row) -> None:
        columns = row.leaves.split()
        assert len(columns) == len(self.queues), f"{row.leaves!r}: one column per leaf"
        self.queues = [[] if c == NOT_TICKED else [LETTERS[x] for x in c] for c in columns]
        self.returned = [""] * len(columns)
        self.events = []

    def __call__(self, leaf: int) -> Status:
        if not self.queues[leaf]:
            self.returned[leaf] += "!"
            return F
        status = self.queues[leaf].pop(0)
        self.returned[leaf] += status.name[0]
        return status

    def observed(self, status: Status) -> Tick:
        halted = tuple(i for kind, i in self.events if kind == Event.HALT)
        return Tick(Status(status), " ".join(r or NOT_TICKED for r in self.returned), halted,
                    tuple(self.events))


Run = tuple[list[Tick], tuple[int, ...]]  # the ticks, and the leaves the final halt halted


def ours(t: Table, dense: bool) -> Run:
    exe = compile_scripted(t.named_tree, dense=dense)
    feed = Feed(len(exe.leaves))
    memory, ticks = exe.initial_memory, []
    for row in t.rows:
        feed.load(row)
        log: list = []
        status, memory = exe.tick(memory, feed, log)
        feed.events = [(kind, i) for kind, i in log]
        ticks.append(feed.observed(status))
    log = []
    exe.halt(memory, log)
    return ticks, tuple(i for kind, i in log if kind == Event.HALT)


def behaviortree_cpp(t: Table) -> Run:
    pytest.importorskip("behaviortreepy")
    from btsynth.sim.reference import ReferenceTree

    leaves = compile_scripted(t.named_tree).leaves
    feed = Feed(len(leaves))

    def called(kind: Event) -> Callable[[int], Status]:
        def call(i: int) -> Status:
            feed.events.append((kind.value, i))
            return feed(i)
        return call

    def halted(i: int) -> None:
        feed.events.append((Event.HALT.value, i))

    reference = ReferenceTree(t.named_tree, called(Event.TICK), called(Event.START),
                              called(Event.RUNNING), halted)
    ticks = []
    for row in t.rows:
        feed.load(row)
        ticks.append(feed.observed(reference.tick()))
    feed.events = []
    reference.halt()
    return ticks, tuple(i for kind, i in feed.events if kind == Event.HALT)


ENGINES: dict[str, Callable[[Table], Run]] = {
    "ours-dense": lambda t: ours(t, dense=True),
    "ours-sparse": lambda t: ours(t, dense=False),
    "behaviortree.cpp": behaviortree_cpp,
}


# --------------------------------------------------------------------------- the tests

@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("t", TABLES, ids=[t.name for t in TABLES])
def test_node_follows_its_table(t, engine):
    ticks, final_halt = ENGINES[engine](t)
    for number, (row, tick) in enumerate(zip(t.rows, ticks, strict=True), 1):
        expected = (row.leaves, row.status, row.halted)
        assert (tick.columns, tick.status, tick.halted) == expected, \
            f"{engine}, tick {number}: leaves {tick.columns!r}, {tick.status.name}, " \
            f"halted {tick.halted}; the table says {row.leaves!r}, {row.status.name}, " \
            f"halted {row.halted}"
    assert final_halt == t.halt, f"{engine}: halting the tree halted {final_halt}"


@pytest.mark.parametrize("t", TABLES, ids=[t.name for t in TABLES])
def test_engines_agree_on_every_leaf_event(t):
    """Beyond the table: the same leaf events (tick, start, running, halt) in the same
    order, so an action halted and ticked again starts over in both."""
    ours_ticks, _ = ours(t, dense=True)
    reference_ticks, _ = behaviortree_cpp(t)
    assert [x.events for x in ours_ticks] == [x.events for x in reference_ticks]


# The world binding (`btsynth.sim.tick`) ticks conditions as tests of world bits, and folds
# neighbouring ones into one test; it logs no condition ticks, so only the statuses show.
# A table whose leaves are all conditions, each ticked at most once a tick, runs there too:
# condition i reads atom f<i>, set when its column says S; a column `-` may read either way.

def conditions_only(t: Table) -> bool:
    return all(n.kind != ACTION_KIND for n in t.tree.walk()) and \
        all(len(column) == 1 for row in t.rows for column in row.leaves.split())


def world_task(n_atoms: int) -> GroundTask:
    predicates = tuple(Predicate(f"f{i}", (), f"F{i}") for i in range(n_atoms))
    spec = Spec("tables", "tables", (), (ObjectDecl("o", "object"),), predicates, (), (), ())
    return GroundTask(spec, tuple(Atom(f"f{i}") for i in range(n_atoms)), frozenset(), 0, 0, 0,
                      ())


def world_tree(tree: Node) -> Node:
    counter = itertools.count()

    def fill(node: Node) -> Node:
        if node.kind == CONDITION_KIND:
            return Node(f"F{next(counter)}", Category.CONDITION)
        return replace(node, children=tuple(fill(c) for c in node.children))
    return fill(tree)


@pytest.mark.parametrize("t", [t for t in TABLES if conditions_only(t)],
                         ids=[t.name for t in TABLES if conditions_only(t)])
@pytest.mark.parametrize("dense", [True, False])
def test_condition_tables_in_the_world_binding(t, dense):
    columns = len(t.rows[0].leaves.split())
    exe = compile_tree(world_tree(t.tree), world_task(columns), dense=dense)
    memories = [exe.initial_memory]
    for number, row in enumerate(t.rows, 1):
        letters = row.leaves.split()
        unticked = [i for i, c in enumerate(letters) if c == NOT_TICKED]
        set_bits = sum(1 << i for i, c in enumerate(letters) if LETTERS.get(c) is S)
        after = set()
        for memory in memories:  # every memory the earlier rows' worlds could leave
            for free in itertools.product((0, 1), repeat=len(unticked)):
                world = set_bits | sum(bit << i for bit, i in zip(free, unticked, strict=True))
                status, _, memory_after = exe.tick(world, memory, lambda i, n: 0)
                assert status is row.status, f"dense={dense}, tick {number}, world {world:b}"
                after.add(memory_after)
        memories = sorted(after, key=repr)


def test_every_built_in_node_has_a_table():
    kinds = {n.kind for t in TABLES for n in t.tree.walk()}
    assert set(BUILTINS) <= kinds, sorted(set(BUILTINS) - kinds)
