"""What each control node and decorator does, as tick-expectation tables (the style of
py_trees' tests): the rows `tests/sim/test_node_tables.py` holds our tick engine and
BehaviorTree.CPP to, and the trees the differential test ticks with random scripts.

A table is a tree whose domain leaves (`C` a condition, `A` an action) are its columns, in
pre-order, and one row per tick: what each leaf returns when it is ticked during that tick,
the status the root must return, and the leaves that must be halted. A column is `-` when
the leaf must not be ticked at all; otherwise one letter per call (`S`, `F`, `R`): a node
that ticks a child again within the same tick (a retry after an action failed while it was
running) has two letters there. The rows say exactly which leaves are ticked, in which tick
and how often: a leaf ticked more often, or less, than its column says fails the row.
`halt` lists the leaves the whole tree's halt must halt after the last row.
"""

from __future__ import annotations

from dataclasses import dataclass

from btsynth.bt.nodes import Category, Node, Status, control
from btsynth.bt.randtree import name_leaves

S, F, R = Status.SUCCESS, Status.FAILURE, Status.RUNNING
LETTERS = {"S": S, "F": F, "R": R}
NOT_TICKED = "-"


def A() -> Node:  # noqa: N802
    return Node("A", Category.ACTION)


def C() -> Node:  # noqa: N802
    return Node("C", Category.CONDITION)


k = control


@dataclass(frozen=True)
class Row:
    leaves: str  # one column per leaf, separated by spaces: "-", or a letter per call
    status: Status  # what the root returns on this tick
    halted: tuple[int, ...] = ()  # the leaves halted during this tick, in order


@dataclass(frozen=True)
class Table:
    name: str
    tree: Node
    rows: tuple[Row, ...]
    halt: tuple[int, ...] = ()  # the leaves the whole tree's halt halts after the last row

    @property
    def named_tree(self) -> Node:
        return name_leaves(self.tree)


def table(name: str, tree: Node, *rows: tuple, halt: tuple[int, ...] = ()) -> Table:
    return Table(name, tree, tuple(Row(*row) for row in rows), halt)


TABLES = (
    # ---------------------------------------------------------------- Sequence
    table("Sequence resumes at its running child and starts over after it ends",
          k("Sequence", A(), A()),
          ("S R", R), ("- S", S), ("R -", R), ("S F", F), ("F -", F), ("S S", S)),
    table("Sequence of conditions stops at the first failure",
          k("Sequence", C(), C(), C()),
          ("S S S", S), ("S F -", F), ("F - -", F)),
    table("Sequence halted by its parent halts its running child",
          k("ReactiveFallback", C(), k("Sequence", A(), A())),
          ("F S R", R), ("S - -", S, (2,)), ("F R -", R), halt=(1,)),
    # ---------------------------------------------------------------- SequenceWithMemory
    # it yields (RUNNING) after a child that succeeded on the tick it started, like
    # BehaviorTree.CPP's asynchronous sequences, and goes on at once after a running child
    table("SequenceWithMemory retries the child that failed, not the ones before it",
          k("SequenceWithMemory", A(), A(), A()),
          ("S - -", R), ("- F -", F), ("- S -", R), ("- - S", S), ("R - -", R),
          ("S R -", R), ("- S S", S)),
    table("SequenceWithMemory keeps its place when its parent halts it",
          k("ReactiveFallback", C(), k("SequenceWithMemory", A(), A())),
          ("F S -", R), ("F - R", R), ("S - -", S, (2,)), ("F - S", S)),
    table("SequenceWithMemory yields after a condition too, and keeps its place",
          k("ReactiveFallback", C(), k("SequenceWithMemory", A(), C(), A())),
          ("F S - -", R), ("F - S -", R), ("F - - R", R), ("S - - -", S, (3,)),
          ("F - - S", S)),
    table("SequenceWithMemory inside a Sequence, then KeepRunningUntilFailure",
          k("Sequence", k("SequenceWithMemory", C(), C(), A()), k("KeepRunningUntilFailure", A())),
          ("S - - -", R), ("- S - -", R), ("- - R -", R), ("- - S S", R), ("- - - F", F),
          ("S - - -", R)),
    # ---------------------------------------------------------------- ReactiveSequence
    table("ReactiveSequence ticks every child from the first on every tick",
          k("ReactiveSequence", C(), A()),
          ("S R", R), ("S R", R), ("F -", F, (1,)), ("S S", S)),
    table("ReactiveSequence halts a later running child when an earlier one runs again",
          k("ReactiveSequence", C(), A(), A()),
          ("S S R", R), ("S R -", R, (2,)), ("S S S", S)),
    table("ReactiveSequence of actions restarts a finished action on every tick",
          k("ReactiveSequence", A(), A(), A()),
          ("R - -", R), ("S R -", R), ("R - -", R, (1,)), ("S S S", S)),
    # ---------------------------------------------------------------- Fallback
    table("Fallback resumes at its running child and starts over after it ends",
          k("Fallback", A(), A()),
          ("F R", R), ("- S", S), ("R -", R), ("S -", S), ("F F", F)),
    table("Fallback of conditions stops at the first success",
          k("Fallback", C(), C(), C()),
          ("F F S", S), ("F S -", S), ("F F F", F)),
    # ---------------------------------------------------------------- ReactiveFallback
    table("ReactiveFallback re-checks its first child and halts the running one",
          k("ReactiveFallback", C(), A()),
          ("F R", R), ("F R", R), ("S -", S, (1,)), ("F F", F), ("F S", S)),
    table("ReactiveFallback halts a later running child when an earlier one runs",
          k("ReactiveFallback", C(), A(), A()),
          ("F F R", R), ("F R -", R, (2,)), ("F R -", R), halt=(1,)),
    table("ReactiveFallback of actions ends with a condition",
          k("ReactiveFallback", A(), A(), C()),
          ("F R -", R), ("R - -", R, (1,)), ("F F F", F), ("F F S", S)),
    # ---------------------------------------------------------------- Parallel
    table("Parallel (all must succeed, one failure fails) does not re-tick finished children",
          k("Parallel", A(), A()),
          ("R R", R), ("S R", R), ("- S", S), ("R F", F, (0,)), ("S S", S), ("R R", R),
          halt=(0, 1)),
    table("Parallel with success_count 1 succeeds at the first success and halts the rest",
          k("Parallel", A(), A(), success_count="1", failure_count="2"),
          ("R R", R), ("R S", S, (0,)), ("S -", S), ("F R", R), ("- F", F)),
    table("Parallel fails as soon as the successes it needs are out of reach",
          k("Parallel", A(), A(), A(), success_count="3", failure_count="3"),
          ("R R R", R), ("F - -", F, (1, 2)), ("S S S", S)),
    table("Parallel with negative thresholds counts them from the number of children",
          k("Parallel", A(), A(), success_count="-1", failure_count="-1"),
          ("R R", R), ("S R", R), ("- S", S), ("F -", F)),
    table("Parallel with success_count 0 succeeds after its first child",
          k("Parallel", A(), A(), A(), success_count="0", failure_count="2"),
          ("R - -", S, (0,)), ("F - -", S)),
    table("Parallel with failure_count 0 fails after its first child",
          k("Parallel", A(), C(), A(), success_count="2", failure_count="0"),
          ("R - -", F, (0,)), ("S - -", F)),
    # ---------------------------------------------------------------- decorators
    table("Inverter swaps success and failure, and passes running",
          k("Inverter", A()),
          ("R", R), ("S", F), ("F", S)),
    table("ForceSuccess turns failure into success",
          k("ForceSuccess", A()),
          ("R", R), ("F", S), ("S", S)),
    table("ForceFailure turns success into failure",
          k("ForceFailure", A()),
          ("R", R), ("S", F), ("F", F)),
    table("RetryUntilSuccessful gives a failed child its next attempt on the next tick",
          k("RetryUntilSuccessful", C(), num_attempts="3"),
          ("F", R), ("F", R), ("F", F), ("S", S), ("F", R), ("S", S)),
    table("RetryUntilSuccessful retries at once a child that failed while it was running",
          k("RetryUntilSuccessful", A(), num_attempts="3"),
          ("R", R), ("FR", R), ("FF", F), ("R", R), ("FS", S)),
    table("RetryUntilSuccessful with num_attempts -1 retries for ever",
          k("RetryUntilSuccessful", A(), num_attempts="-1"),
          ("F", R), ("F", R), ("F", R), ("R", R), ("S", S)),
    table("RetryUntilSuccessful retries a whole Sequence, at once when it failed running",
          k("RetryUntilSuccessful", k("Sequence", C(), A()), num_attempts="-1"),
          ("F -", R), ("S R", R), ("F F", R), ("S S", S)),
    table("RetryUntilSuccessful with num_attempts 0 fails without ticking its child",
          k("RetryUntilSuccessful", A(), num_attempts="0"),
          ("-", F), ("-", F)),
    table("Repeat runs its child num_cycles times, one success a tick",
          k("Repeat", C(), num_cycles="2"),
          ("S", R), ("S", S), ("F", F), ("S", R), ("F", F), ("S", R), ("S", S)),
    table("Repeat runs again at once a child that succeeded while it was running",
          k("Repeat", A(), num_cycles="2"),
          ("R", R), ("SR", R), ("S", S), ("R", R), ("F", F)),
    table("Repeat with num_cycles -1 repeats until a failure",
          k("Repeat", A(), num_cycles="-1"),
          ("S", R), ("S", R), ("R", R), ("SR", R), ("F", F)),
    table("Repeat with num_cycles 0 succeeds without ticking its child",
          k("Repeat", C(), num_cycles="0"),
          ("-", S), ("-", S)),
    table("KeepRunningUntilFailure turns success into running",
          k("KeepRunningUntilFailure", A()),
          ("S", R), ("R", R), ("S", R), ("F", F), ("S", R)),
    table("ForceFailure and ForceSuccess in a Fallback",
          k("Fallback", k("ForceFailure", A()), k("ForceSuccess", C()), A()),
          ("S F -", S), ("R - -", R), ("F S -", S)),
    table("a decorator halted by its parent halts its running child",
          k("ReactiveFallback", C(), k("Inverter", A()), k("ForceSuccess", A())),
          ("F R -", R), ("S - -", S, (1,)), ("F S R", R), ("S - -", S, (2,))),
    # ---------------------------------------------------------------- leaves and SubTree
    table("AlwaysSuccess and AlwaysFailure are constant leaves",
          k("Sequence", k("AlwaysSuccess"), A(), k("Fallback", k("AlwaysFailure"), A())),
          ("R -", R), ("S S", S), ("F -", F)),
    table("a SubTree passes its body's status through and is halted with it",
          k("ReactiveFallback", C(), k("SubTree", k("Sequence", A(), A()), ID="body")),
          ("F S R", R), ("F - S", S), ("F R -", R), ("S - -", S, (1,)), ("F F -", F)),
)
