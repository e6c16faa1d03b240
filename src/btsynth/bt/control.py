"""The one implementation of BehaviorTree.CPP v4 control-node semantics (DESIGN §4).

A tree is compiled once into closures over a flat memory: a list of ints, one slot per
stateful node, all 0 when fresh. Bit 0 of a slot is "this node's status is RUNNING"; the
higher bits hold the node's own state (current child, Parallel results, retry count, action
progress). Leaves come from a *binding* (scripted statuses for the differential test, or the
world model of DESIGN §5), so every binding runs the same control code.

Semantics follow BehaviorTree.CPP 4.x, checked against the real engine (behaviortreepy):
- Sequence / Fallback resume at their RUNNING child and reset when they complete; halting
  resets them.
- SequenceWithMemory keeps its current child on FAILURE and on halt; it resets only when
  all children succeeded. When a child that was not RUNNING before the tick succeeds and
  more children follow, it returns RUNNING (BT.CPP's wake-up yield) and resumes there.
- ReactiveSequence / ReactiveFallback tick from child 0 every tick; when child i returns
  RUNNING, or completes the node, every other child that is RUNNING (necessarily one with
  index > i) is halted after child i was ticked. Several children may become RUNNING on
  successive ticks (BT.CPP's exception for that is off by default).
- Parallel keeps finished children's results and does not tick them again; thresholds are
  checked after every child (success_count / failure_count < 0 mean n + 1 + value); on
  completion the running children are halted in order.
- RetryUntilSuccessful / Repeat loop within one tick, but yield RUNNING after a child that
  completed without having been RUNNING (wake-up), like SequenceWithMemory.
- Halting a node halts its RUNNING descendants in child order; a halted action loses its
  progress.

Memory is a canonical value: equal behaviour, equal tuple (unbounded counters of
RetryUntilSuccessful(-1)/Repeat(-1) are not kept).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Protocol

from btsynth.bt.nodes import BUILTINS, Category, Node
from btsynth.errors import InputError

RUNNING, SUCCESS, FAILURE = 1, 2, 3

TickFn = Callable[[list, object], int]
HaltFn = Callable[[list, object], None]


# A pure test of the world state (context attribute `world`): SUCCESS iff
# world & pos == pos and not world & neg. NEVER_TEST can never hold (world states are >= 0).
Test = tuple[int, int]
NEVER_TEST: Test = (-1, 0)


@dataclass(frozen=True)
class Compiled:
    """A compiled subtree: `tick(memory, context) -> status`; `halt` only if it can run."""

    tick: TickFn
    halt: HaltFn | None = None
    slot: int | None = None  # bit 0 of memory[slot] says "RUNNING"; None: never RUNNING
    test: Test | None = None  # set when the subtree is a side-effect-free world test


def test_node(test: Test) -> Compiled:
    """A compiled world test (used by bindings for condition leaves)."""
    pos, neg = test

    def tick(m: list, c) -> int:
        w = c.world
        return SUCCESS if w & pos == pos and not w & neg else FAILURE
    return Compiled(tick, test=test)


def _any_test(tests: tuple[Test, ...]) -> Compiled:
    def tick(m: list, c) -> int:
        w = c.world
        for pos, neg in tests:
            if w & pos == pos and not w & neg:
                return SUCCESS
        return FAILURE
    return Compiled(tick)


def _group_tests(kids: tuple[Compiled, ...], conjunctive: bool) -> tuple[Compiled, ...]:
    """Merge runs of consecutive world tests into one child: a conjunction under a
    (Reactive)Sequence, a disjunction under a (Reactive)Fallback. Tests have no side
    effects and never run, so the merged child behaves exactly like the run it replaces."""
    out: list[Compiled] = []
    run: list[Test] = []

    def flush() -> None:
        if not run:
            return
        if len(run) == 1:
            out.append(test_node(run[0]))
        elif conjunctive:
            pos = neg = 0
            for p, n in run:
                pos, neg = pos | p, neg | n
            out.append(test_node(NEVER_TEST if pos == -1 or pos & neg else (pos, neg)))
        else:
            out.append(_any_test(tuple(run)))
        run.clear()

    for kid in kids:
        if kid.test is not None:
            run.append(kid.test)
        else:
            flush()
            out.append(kid)
    flush()
    return tuple(out)


class LeafBinding(Protocol):
    def leaf(self, node: Node, allocate: Callable[[], int]) -> Compiled:
        """Compile a domain Condition or Action leaf."""


def _halt_all(kids: tuple[Compiled, ...], slot: int, keep_mask: int = 0) -> HaltFn:
    runnable = tuple((k.slot, k.halt) for k in kids if k.slot is not None and k.halt is not None)

    def halt(m: list, c) -> None:
        m[slot] &= keep_mask
        for s, h in runnable:
            if m[s] & 1:
                h(m, c)
    return halt


def _halt_indexed(kids: tuple[Compiled, ...], slot: int, keep_mask: int = 0) -> HaltFn:
    """Halt for nodes with at most one RUNNING child, whose index is memory[slot] >> 1."""
    halts = tuple((k.slot, k.halt) if k.slot is not None and k.halt is not None else None
                  for k in kids)
    n = len(halts)

    def halt(m: list, c) -> None:
        i = m[slot] >> 1
        m[slot] &= keep_mask
        entry = halts[i] if i < n else None
        if entry is not None and m[entry[0]] & 1:
            entry[1](m, c)
    return halt


def _int_port(node: Node, key: str) -> int:
    default = dict(BUILTINS[node.kind][1])[key]
    raw = node.port(key, default)
    try:
        return int(raw)
    except (TypeError, ValueError):
        raise InputError(f"{node.kind} {node.name or ''}: port {key} must be an integer, "
                         f"found {raw!r}") from None


def _sequence(node: Node, kids: tuple[Compiled, ...], slot: int) -> Compiled:
    kids = _group_tests(kids, conjunctive=True)
    if len(kids) == 1 and kids[0].test is not None:
        return kids[0]  # only tests: the node is a test itself (its slot stays 0)
    ticks = tuple(k.tick for k in kids)
    n = len(ticks)

    def tick(m: list, c) -> int:
        i = m[slot] >> 1
        while i < n:
            status = ticks[i](m, c)
            if status == SUCCESS:
                i += 1
                continue
            if status == RUNNING:
                m[slot] = (i << 1) | 1
                return RUNNING
            m[slot] = 0
            return FAILURE
        m[slot] = 0
        return SUCCESS
    return Compiled(tick, _halt_indexed(kids, slot), slot)


def _fallback(node: Node, kids: tuple[Compiled, ...], slot: int) -> Compiled:
    kids = _group_tests(kids, conjunctive=False)
    if len(kids) == 1 and kids[0].test is not None:
        return kids[0]  # only tests: the node is a test itself (its slot stays 0)
    ticks = tuple(k.tick for k in kids)
    n = len(ticks)

    def tick(m: list, c) -> int:
        i = m[slot] >> 1
        while i < n:
            status = ticks[i](m, c)
            if status == FAILURE:
                i += 1
                continue
            if status == RUNNING:
                m[slot] = (i << 1) | 1
                return RUNNING
            m[slot] = 0
            return SUCCESS
        m[slot] = 0
        return FAILURE
    return Compiled(tick, _halt_indexed(kids, slot), slot)


def _running_probe(kid: Compiled) -> Callable[[list], int]:
    if kid.slot is None:
        return lambda m: 0
    s = kid.slot
    return lambda m: m[s] & 1


def _sequence_with_memory(node: Node, kids: tuple[Compiled, ...], slot: int) -> Compiled:
    ticks = tuple(k.tick for k in kids)
    probes = tuple(_running_probe(k) for k in kids)
    n = len(ticks)

    def tick(m: list, c) -> int:
        i = m[slot] >> 1
        while i < n:
            was_running = probes[i](m)
            status = ticks[i](m, c)
            if status == RUNNING:
                m[slot] = (i << 1) | 1
                return RUNNING
            if status == FAILURE:
                m[slot] = i << 1  # keeps its place: resumes at this child
                return FAILURE
            i += 1
            if not was_running and i < n:
                m[slot] = (i << 1) | 1  # BT.CPP's wake-up yield
                return RUNNING
        m[slot] = 0
        return SUCCESS
    # halting keeps the current child (BT.CPP does not reset it)
    return Compiled(tick, _halt_indexed(kids, slot, keep_mask=~1), slot)


def _reactive(kids: tuple[Compiled, ...], slot: int, go_on: int) -> Compiled:
    """ReactiveSequence (go_on = SUCCESS) and ReactiveFallback (go_on = FAILURE).

    At most one child is RUNNING between ticks (the others were halted), so the slot keeps
    its index r: (r << 1) | 1 while RUNNING, 0 otherwise. A leading world test (the PPA's
    postcondition, a guard's preconditions) is evaluated inline.
    """
    kids = _group_tests(kids, conjunctive=go_on == SUCCESS)
    if len(kids) == 1 and kids[0].test is not None:
        return kids[0]  # only tests: the node is a test itself (its slot stays 0)
    ticks = tuple(k.tick for k in kids)
    halts = tuple(k.halt for k in kids)
    n = len(ticks)
    finished = SUCCESS if go_on == SUCCESS else FAILURE
    lead = kids[0].test
    if lead is None:
        start, pos, neg, stop_if = 0, 0, 0, False
    else:
        start, (pos, neg) = 1, lead
        stop_if = go_on == FAILURE  # a fallback stops when the test holds
    leave = SUCCESS if stop_if else FAILURE  # status returned when the lead test stops us

    def tick(m: list, c) -> int:
        v = m[slot]
        running = v >> 1 if v else -1
        if start:
            w = c.world
            if (w & pos == pos and not w & neg) == stop_if:
                if running > 0:
                    halts[running](m, c)
                m[slot] = 0
                return leave
        for i in range(start, n):
            status = ticks[i](m, c)
            if status == go_on:
                continue
            if running > i:  # halt the RUNNING child to the right (not ticked this time)
                halts[running](m, c)
            m[slot] = (i << 1) | 1 if status == RUNNING else 0
            return status
        m[slot] = 0  # every child was ticked and completed, the running one included
        return finished
    return Compiled(tick, _halt_indexed(kids, slot), slot)


def _reactive_sequence(node: Node, kids: tuple[Compiled, ...], slot: int) -> Compiled:
    return _reactive(kids, slot, SUCCESS)


def _reactive_fallback(node: Node, kids: tuple[Compiled, ...], slot: int) -> Compiled:
    return _reactive(kids, slot, FAILURE)


def _threshold(node: Node, key: str, n: int) -> int:
    value = _int_port(node, key)
    threshold = n + 1 + value if value < 0 else value
    if threshold < 0 or threshold > n:
        raise InputError(f"Parallel {node.name or ''}: {key}={value} does not fit "
                         f"{n} children")
    return threshold


def _parallel(node: Node, kids: tuple[Compiled, ...], slot: int) -> Compiled:
    ticks = tuple(k.tick for k in kids)
    halts = tuple((k.slot, k.halt) if k.slot is not None and k.halt is not None else None
                  for k in kids)
    n = len(ticks)
    need_success = _threshold(node, "success_count", n)
    need_failure = _threshold(node, "failure_count", n)
    full = (1 << n) - 1
    degenerate = need_success == 0 or need_failure == 0  # completes after the first child

    def halt_unfinished(m: list, c, unfinished: int) -> None:
        """Halt, in child order, the RUNNING children among the `unfinished` bit set."""
        while unfinished:
            low = unfinished & -unfinished
            unfinished ^= low
            entry = halts[low.bit_length() - 1]
            if entry is not None and m[entry[0]] & 1:
                entry[1](m, c)

    def tick(m: list, c) -> int:
        v = m[slot]
        succeeded = (v >> 1) & full
        failed = v >> (n + 1)
        n_success = succeeded.bit_count()
        n_failure = failed.bit_count()
        pending = full & ~(succeeded | failed)  # finished children are not ticked again
        while pending:
            bit = pending & -pending
            pending ^= bit
            status = ticks[bit.bit_length() - 1](m, c)
            if status == SUCCESS:
                succeeded |= bit
                n_success += 1
            elif status == FAILURE:
                failed |= bit
                n_failure += 1
            elif not degenerate:
                continue  # RUNNING changes no count: the thresholds cannot be met now
            if n_success >= need_success:
                m[slot] = 0
                halt_unfinished(m, c, full & ~(succeeded | failed))
                return SUCCESS
            if n - n_failure < need_success or n_failure == need_failure:
                m[slot] = 0
                halt_unfinished(m, c, full & ~(succeeded | failed))
                return FAILURE
        m[slot] = 1 | (succeeded << 1) | (failed << (n + 1))
        return RUNNING

    def halt(m: list, c) -> None:
        v = m[slot]
        m[slot] = 0
        halt_unfinished(m, c, full & ~(((v >> 1) & full) | (v >> (n + 1))))
    return Compiled(tick, halt, slot)


def _loop_decorator(node: Node, kid: Compiled, slot: int, stop_on: int, port: str) -> Compiled:
    """RetryUntilSuccessful (stop_on SUCCESS) and Repeat (stop_on FAILURE)."""
    limit = _int_port(node, port)
    forever = limit == -1
    child = kid.tick
    probe = _running_probe(kid)
    exhausted = FAILURE if stop_on == SUCCESS else SUCCESS  # the looping status, when used up

    def tick(m: list, c) -> int:
        count = m[slot] >> 1
        while forever or count < limit:
            was_running = probe(m)
            status = child(m, c)
            if status == RUNNING:
                m[slot] = (count << 1) | 1
                return RUNNING
            if status == stop_on:
                m[slot] = 0
                return stop_on
            if not forever:
                count += 1
            if (forever or count < limit) and not was_running:
                m[slot] = (count << 1) | 1  # BT.CPP's wake-up yield
                return RUNNING
        m[slot] = 0
        return exhausted
    return Compiled(tick, _halt_all((kid,), slot), slot)


def _retry(node: Node, kids: tuple[Compiled, ...], slot: int) -> Compiled:
    return _loop_decorator(node, kids[0], slot, SUCCESS, "num_attempts")


def _repeat(node: Node, kids: tuple[Compiled, ...], slot: int) -> Compiled:
    return _loop_decorator(node, kids[0], slot, FAILURE, "num_cycles")


def _keep_running_until_failure(node: Node, kids: tuple[Compiled, ...], slot: int) -> Compiled:
    child = kids[0].tick

    def tick(m: list, c) -> int:
        status = child(m, c)
        if status == FAILURE:
            m[slot] = 0
            return FAILURE
        m[slot] = 1
        return RUNNING
    return Compiled(tick, _halt_all(kids, slot), slot)


_FLIP = (0, RUNNING, FAILURE, SUCCESS)
_FORCE_SUCCESS = (0, RUNNING, SUCCESS, SUCCESS)
_FORCE_FAILURE = (0, RUNNING, FAILURE, FAILURE)


def _invert_test(test: Test) -> Test | None:
    pos, neg = test
    if test == NEVER_TEST:
        return (0, 0)
    if test == (0, 0):
        return NEVER_TEST
    if neg == 0 and pos.bit_count() == 1:
        return (0, pos)
    if pos == 0 and neg.bit_count() == 1:
        return (neg, 0)
    return None  # the negation of a conjunction is not a conjunction


_TEST_MAPS = {
    "flip": _invert_test,
    "success": lambda test: (0, 0),
    "failure": lambda test: NEVER_TEST,
}


def _mapping_decorator(table: tuple[int, ...], test_map: str):
    """Decorators that only map the child's status share the child's slot and halt."""
    def build(node: Node, kids: tuple[Compiled, ...]) -> Compiled:
        kid = kids[0]
        if kid.test is not None:
            mapped = _TEST_MAPS[test_map](kid.test)
            if mapped is not None:
                return test_node(mapped)
        child = kid.tick

        def tick(m: list, c) -> int:
            return table[child(m, c)]
        return Compiled(tick, kid.halt, kid.slot)
    return build


def _constant(status: int):
    def build(node: Node, kids: tuple[Compiled, ...]) -> Compiled:
        return Compiled(lambda m, c: status)
    return build


def _subtree(node: Node, kids: tuple[Compiled, ...]) -> Compiled:
    return kids[0]


# kind -> builder that owns a memory slot
_STATEFUL = {
    "Sequence": _sequence,
    "Fallback": _fallback,
    "SequenceWithMemory": _sequence_with_memory,
    "ReactiveSequence": _reactive_sequence,
    "ReactiveFallback": _reactive_fallback,
    "Parallel": _parallel,
    "RetryUntilSuccessful": _retry,
    "Repeat": _repeat,
    "KeepRunningUntilFailure": _keep_running_until_failure,
}
# kind -> builder without memory of its own
_STATELESS = {
    "Inverter": _mapping_decorator(_FLIP, "flip"),
    "ForceSuccess": _mapping_decorator(_FORCE_SUCCESS, "success"),
    "ForceFailure": _mapping_decorator(_FORCE_FAILURE, "failure"),
    "AlwaysSuccess": _constant(SUCCESS),
    "AlwaysFailure": _constant(FAILURE),
    "SubTree": _subtree,
}


@dataclass(frozen=True)
class Program:
    root: Compiled
    slots: int


class _SlotCounter:
    def __init__(self) -> None:
        self.count = 0

    def __call__(self) -> int:
        self.count += 1
        return self.count - 1


def _check_shape(node: Node) -> None:
    category = BUILTINS[node.kind][0]
    n = len(node.children)
    if category is Category.DECORATOR and n != 1:
        raise InputError(f"decorator {node.kind} must have exactly one child, found {n}")
    if category is Category.SUBTREE and n != 1:
        raise InputError(f"SubTree {node.port('ID')} must have exactly one child, found {n}")
    if category is Category.CONTROL and n == 0:
        raise InputError(f"control node {node.kind} must have at least one child")
    if category is Category.ACTION and n:
        raise InputError(f"{node.kind} is a leaf, found {n} children")


MAX_DEPTH = 400  # ticking recurses once per level; Python's default limit is 1000 frames


def _deeper_than(tree: Node, limit: int) -> bool:
    """Iterative (a recursive depth would itself overflow on the trees it must refuse)."""
    stack = [(tree, 1)]
    while stack:
        node, level = stack.pop()
        if level > limit:
            return True
        stack.extend((c, level + 1) for c in node.children)
    return False


def compile_program(tree: Node, binding: LeafBinding) -> Program:
    """Compile `tree`'s control structure, with leaves from `binding`."""
    if _deeper_than(tree, MAX_DEPTH):
        raise InputError(f"the tree is nested deeper than {MAX_DEPTH} levels")
    allocate = _SlotCounter()

    def build(node: Node) -> Compiled:
        if node.kind not in BUILTINS:
            if node.children or node.category not in (Category.CONDITION, Category.ACTION):
                raise InputError(f"unknown node kind {node.kind}")
            return binding.leaf(node, allocate)
        _check_shape(node)
        if node.kind in _STATELESS:
            return _STATELESS[node.kind](node, tuple(build(c) for c in node.children))
        slot = allocate()  # pre-order slot numbering: deterministic
        kids = tuple(build(c) for c in node.children)
        return _STATEFUL[node.kind](node, kids, slot)

    root = build(tree)
    return Program(root, allocate.count)


def supported_kinds() -> tuple[str, ...]:
    return tuple(sorted(set(_STATEFUL) | set(_STATELESS)))
