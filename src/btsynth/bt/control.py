"""The one implementation of BehaviorTree.CPP v4 control-node semantics (docs/design.md §4).

A tree is compiled once into generated Python functions (`codegen`), one per node, over a
memory of int slots: one slot per stateful node (numbered in pre-order), 0 when fresh. Bit
0 of a slot is "this node's status is RUNNING"; the higher bits hold the node's own state
(current child, Parallel results, retry count, action progress). Small trees keep a dense
memory, large ones a sparse one (`codegen.MemoryLayout`). Leaves come from a *binding*
(scripted statuses for the differential test, or the world model of docs/design.md §5), so every
binding runs the same control code.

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

Memory is a canonical value: equal behaviour, equal memory (unbounded counters of
RetryUntilSuccessful(-1)/Repeat(-1) are not kept; a sparse memory leaves zero slots out).

Each builder below returns a `Compiled` whose `tick` is a generated function; the source it
generates is a line-by-line transcription of the semantics above (read `Program.source` to
see a tree's code).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from typing import Any, Protocol

from btsynth.bt.codegen import (
    BLOCK_CHILDREN,
    Generator,
    MemoryLayout,
    collector_paused,
    is_dense,
)
from btsynth.bt.nodes import BUILTINS, Category, Node, Status
from btsynth.common import Event
from btsynth.errors import InputError, LimitReached

RUNNING, SUCCESS, FAILURE = int(Status.RUNNING), int(Status.SUCCESS), int(Status.FAILURE)
_STATUSES = tuple(Status)  # int status -> Status
_HALT = Event.HALT.value  # the log's word for a halted leaf, as a plain string

TickFn = Callable[[Any, Any], int]  # (mutable memory, context) -> status
HaltFn = Callable[[Any, Any], None]


# A pure test of the world state (context attribute `world`): SUCCESS iff
# world & pos == pos and not world & neg. NEVER_TEST can never hold (world states are >= 0).
# Every test also ORs the bits it looks at into the context attribute `reads`: the world
# bits a tick depended on (with the bits its actions' effects wrote), which lets the
# verifier reuse one tick's result for every world that agrees on them (explore.py).
Test = tuple[int, int]
NEVER_TEST: Test = (-1, 0)


def read_mask(tests: tuple[Test, ...]) -> int:
    """The world bits that deciding `tests` looks at."""
    mask = 0
    for pos, neg in tests:
        if (pos, neg) != NEVER_TEST:
            mask |= pos | neg
    return mask


@dataclass(frozen=True)
class Compiled:
    """A compiled subtree: `tick(memory, context) -> status`; `halt` only if it can run.

    `expr`, when set, is a Python expression with the same effect as `tick(m, c)`, written
    over the names of the tree's namespace, so that a generated parent can inline it (and
    `lines`, statements to the same effect);
    `any_of`, when set, says the subtree is a pure world test that holds iff one of these
    tests holds (a parent inlines it as a condition)."""

    tick: TickFn
    halt: HaltFn | None = None
    slot: int | None = None  # bit 0 of memory[slot] says "RUNNING"; None: never RUNNING
    test: Test | None = None  # set when the subtree is a side-effect-free world test
    expr: str | None = None
    any_of: tuple[Test, ...] | None = None
    lines: tuple[str, ...] | None = None  # statements that tick it, leaving its status in
    # `s` (a leaf inlined into its generated parent; they may only use m, c, s and `_a*`
    # locals)


def test_node(test: Test) -> Compiled:
    """A compiled world test (used by bindings for condition leaves)."""
    pos, neg = test
    mask = read_mask((test,))

    def tick(m, c) -> int:
        w = c.world
        c.reads |= mask
        return SUCCESS if w & pos == pos and not w & neg else FAILURE
    return Compiled(tick, test=test, any_of=(test,))


def _any_test(tests: tuple[Test, ...]) -> Compiled:
    mask = read_mask(tests)

    def tick(m, c) -> int:
        w = c.world
        c.reads |= mask
        for pos, neg in tests:
            if w & pos == pos and not w & neg:
                return SUCCESS
        return FAILURE
    return Compiled(tick, any_of=tests)


def _test_source(test: Test, w: str) -> str:
    """Python source of `test` on the world state named `w`."""
    pos, neg = test
    if test == NEVER_TEST:
        return "False"
    if pos == 0:
        return f"not {w} & {neg}" if neg else "True"
    if neg == 0:
        return f"{w} & {pos} == {pos}"
    return f"{w} & {pos} == {pos} and not {w} & {neg}"


def _condition_source(tests: tuple[Test, ...]) -> str:
    """Python source, in parentheses, of "one of `tests` holds" on the world `w`."""
    return "(" + " or ".join(f"({_test_source(t, 'w')})" for t in tests) + ")"


def _read_source(tests: tuple[Test, ...]) -> list[str]:
    """Lines that load the world into `w` and record what `tests` look at."""
    mask = read_mask(tests)
    return ["w = c.world"] + ([f"c.reads |= {mask}"] if mask else [])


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
    def register(self, node: Node, slot: int | None) -> Any:
        """Check a domain Condition or Action leaf against the binding, before anything is
        compiled: every leaf of the tree, in pre-order (InputError for a bad one). `slot` is
        an action's memory slot (None for a condition). Returns what `leaf` needs."""

    def leaf(self, node: Node, registered: Any, gen: Generator) -> Compiled:
        """Compile a leaf from what `register` returned for it; `gen.dense` is the memory
        layout (an action reads its slot with `m[slot]` or `m.get(slot, 0)`, resets it
        with `m[slot] = 0` or `m.pop(slot, None)`)."""


def leaf_halt(slot: int, index: int, dense: bool) -> HaltFn:
    """The halt of a stateful leaf (scripted or world action): its slot back to fresh, and a
    ("halt", index) event in the log."""
    def halt(m, c) -> None:
        if dense:
            m[slot] = 0
        else:
            m.pop(slot, None)
        if c.log is not None:
            c.log.append((_HALT, index))
    return halt


def _halt_entry(kid: Compiled) -> tuple[int, HaltFn] | None:
    """(slot, halt) of a child that can be RUNNING; None for one that never runs."""
    if kid.slot is None or kid.halt is None:
        return None
    return kid.slot, kid.halt


# Halting is rarer than ticking, so halt functions are plain closures (generating them
# would double the source a tree compiles to); `dense` selects the memory layout's reads.

def _halt_all(kids: tuple[Compiled, ...], slot: int, gen: Generator) -> HaltFn:
    """Reset the node and halt, in child order, every RUNNING child."""
    dense = gen.dense
    runnable = tuple(e for e in map(_halt_entry, kids) if e is not None)

    def halt(m, c) -> None:
        if dense:
            m[slot] = 0
        else:
            m.pop(slot, None)
        for s, h in runnable:
            if (m[s] if dense else m.get(s, 0)) & 1:
                h(m, c)
    return halt


def _halt_indexed(kids: tuple[Compiled, ...], slot: int, gen: Generator,
                  keep_place: bool = False) -> HaltFn:
    """Halt for nodes with at most one RUNNING child, whose index is memory[slot] >> 1;
    `keep_place` keeps that index (SequenceWithMemory), else the node is reset."""
    dense = gen.dense
    halts = tuple(map(_halt_entry, kids))
    n = len(halts)

    def halt(m, c) -> None:
        v = m[slot] if dense else m.get(slot, 0)
        kept = v & -2 if keep_place else 0
        if kept or dense:
            m[slot] = kept
        else:
            m.pop(slot, None)
        i = v >> 1
        entry = halts[i] if i < n else None
        if entry is not None and (m[entry[0]] if dense else m.get(entry[0], 0)) & 1:
            entry[1](m, c)
    return halt


def _halt_unfinished(kids: tuple[Compiled, ...], gen: Generator):
    """`halt(m, c, unfinished)`: halt, in child order, the RUNNING children among the
    `unfinished` bit set (Parallel)."""
    dense = gen.dense
    halts = tuple(map(_halt_entry, kids))

    def halt(m, c, unfinished: int) -> None:
        while unfinished:
            low = unfinished & -unfinished
            unfinished ^= low
            entry = halts[low.bit_length() - 1]
            if entry is not None and (m[entry[0]] if dense else m.get(entry[0], 0)) & 1:
                entry[1](m, c)
    return halt


def _int_port(node: Node, key: str) -> int:
    default = dict(BUILTINS[node.kind][1])[key]
    raw = node.port(key, default)
    try:
        if raw is None:
            raise TypeError(key)
        return int(raw)
    except (TypeError, ValueError):
        raise InputError(f"{node.kind} {node.name or ''}: port {key} must be an integer, "
                         f"found {raw!r}") from None


def _was_running(kid: Compiled, gen: Generator) -> str:
    return f"{gen.get(kid.slot)} & 1" if kid.slot is not None else "0"


def _chain(kids: tuple[Compiled, ...], slot: int, go_on: int, gen: Generator) -> Compiled:
    """Sequence (go_on = SUCCESS) and Fallback (go_on = FAILURE).

    The slot holds (i << 1) | 1 while child i is RUNNING, else 0; the next tick resumes at
    child i. Child k is guarded by `if i <= k` only when a later child can be RUNNING."""
    kids = _group_tests(kids, conjunctive=go_on == SUCCESS)
    if len(kids) == 1 and kids[0].test is not None:
        return kids[0]  # only tests: the node is a test itself (its slot stays 0)
    stop = FAILURE if go_on == SUCCESS else SUCCESS  # the status that ends the node early
    last = max((k for k, kid in enumerate(kids) if kid.slot is not None), default=0)
    prelude = [f"i = {gen.get(slot)} >> 1"] if last > 0 else []
    groups = []
    for k, kid in enumerate(kids):
        pad = ""
        group = []
        if k < last:
            group.append(f"if i <= {k}:")
            pad = "    "
        if kid.any_of is not None:
            holds = _condition_source(kid.any_of)
            group += [pad + line for line in _read_source(kid.any_of)]
            group += [pad + (f"if {holds}:" if stop == SUCCESS else f"if not {holds}:"),
                      pad + f"    {gen.clear(slot)}",
                      pad + f"    return {stop}"]
        else:
            group += gen.tick_lines(kid, pad)
            group += [pad + f"if s != {go_on}:",
                      pad + f"    if s == {RUNNING}:",
                      pad + f"        m[{slot}] = {(k << 1) | 1}",
                      pad + f"        return {RUNNING}",
                      pad + f"    {gen.clear(slot)}",
                      pad + "    return s"]
        groups.append(group)
    tick, expr = gen.define_children("_seq" if go_on == SUCCESS else "_fb", prelude, groups,
                                     [gen.clear(slot), f"return {go_on}"])
    return Compiled(tick, _halt_indexed(kids, slot, gen), slot, expr=expr)


def _sequence(node: Node, kids: tuple[Compiled, ...], slot: int, gen: Generator) -> Compiled:
    return _chain(kids, slot, SUCCESS, gen)


def _fallback(node: Node, kids: tuple[Compiled, ...], slot: int, gen: Generator) -> Compiled:
    return _chain(kids, slot, FAILURE, gen)


def _sequence_with_memory(node: Node, kids: tuple[Compiled, ...], slot: int,
                          gen: Generator) -> Compiled:
    """The slot holds the current child i: (i << 1) | 1 while RUNNING, i << 1 after a
    FAILURE (it resumes there); it may be any child, so every child but the last is
    guarded by `if i <= k`."""
    n = len(kids)
    prelude = [f"i = {gen.get(slot)} >> 1"] if n > 1 else []
    groups = []
    for k, kid in enumerate(kids):
        pad = "    " if k < n - 1 else ""
        group = [f"if i <= {k}:"] if pad else []
        group += [pad + f"r = {_was_running(kid, gen)}"] + gen.tick_lines(kid, pad)
        group += [pad + f"if s == {RUNNING}:",
                  pad + f"    m[{slot}] = {(k << 1) | 1}",
                  pad + f"    return {RUNNING}",
                  pad + f"if s == {FAILURE}:",
                  pad + f"    {gen.put(slot, k << 1)}  # keeps its place: resumes here",
                  pad + f"    return {FAILURE}"]
        if k < n - 1:
            group += [pad + "if not r:",
                      pad + f"    m[{slot}] = {((k + 1) << 1) | 1}  # BT.CPP's wake-up yield",
                      pad + f"    return {RUNNING}"]
        groups.append(group)
    tick, expr = gen.define_children("_swm", prelude, groups,
                                     [gen.clear(slot), f"return {SUCCESS}"])
    # halting keeps the current child (BT.CPP does not reset it)
    return Compiled(tick, _halt_indexed(kids, slot, gen, keep_place=True), slot, expr=expr)


def _reactive(kids: tuple[Compiled, ...], slot: int, go_on: int, gen: Generator) -> Compiled:
    """ReactiveSequence (go_on = SUCCESS) and ReactiveFallback (go_on = FAILURE).

    At most one child is RUNNING between ticks (the others were halted), so the slot keeps
    its index r: (r << 1) | 1 while RUNNING, 0 otherwise. Every child is ticked in order
    (world tests inline); when child k returns something other than `go_on`, the RUNNING
    child r > k (not ticked this time) is halted and the node returns. The slot is only
    read then, and only if a child right of k can be RUNNING: a tick that passes through
    the node costs no memory access.
    """
    kids = _group_tests(kids, conjunctive=go_on == SUCCESS)
    if len(kids) == 1 and kids[0].test is not None:
        return kids[0]  # only tests: the node is a test itself (its slot stays 0)
    halts = gen.name(tuple(k.halt for k in kids), "_hs")
    last = max((k for k, kid in enumerate(kids) if kid.slot is not None), default=-1)
    groups = []
    for k, kid in enumerate(kids):
        halt_right = [f"    r = {gen.get(slot)} >> 1",  # 0 also when nothing is RUNNING
                      f"    if r > {k}:",
                      f"        {halts}[r](m, c)"] if last > k else []
        if kid.any_of is not None:
            holds = _condition_source(kid.any_of)
            stop = SUCCESS if go_on == FAILURE else FAILURE  # the status of a stopping test
            group = _read_source(kid.any_of)
            group += [f"if {holds}:" if stop == SUCCESS else f"if not {holds}:"]
            group += halt_right + [f"    {gen.clear(slot)}", f"    return {stop}"]
        else:
            group = gen.tick_lines(kid) + [f"if s != {go_on}:"] + halt_right
            group += [f"    if s == {RUNNING}:", f"        m[{slot}] = {(k << 1) | 1}",
                      "    else:", f"        {gen.clear(slot)}", "    return s"]
        groups.append(group)
    tick, expr = gen.define_children("_rseq" if go_on == SUCCESS else "_rfb", [], groups,
                                     [gen.clear(slot), f"return {go_on}"])
    return Compiled(tick, _halt_indexed(kids, slot, gen), slot, expr=expr)


def _reactive_sequence(node: Node, kids: tuple[Compiled, ...], slot: int,
                       gen: Generator) -> Compiled:
    return _reactive(kids, slot, SUCCESS, gen)


def _reactive_fallback(node: Node, kids: tuple[Compiled, ...], slot: int,
                       gen: Generator) -> Compiled:
    return _reactive(kids, slot, FAILURE, gen)


def _threshold(node: Node, key: str, n: int) -> int:
    value = _int_port(node, key)
    threshold = n + 1 + value if value < 0 else value
    if threshold < 0 or threshold > n:
        raise InputError(f"Parallel {node.name or ''}: {key}={value} does not fit "
                         f"{n} children")
    return threshold


LITERAL_BITS = 64  # a wider bit set in generated code is a name or an expression


def _mask(bits: int, gen: Generator) -> str:
    """Source of a bit set: a literal when it is short, else a name bound to it (a literal
    in every child's statements would make the source, and compiling it, grow with the
    square of the children; a decimal literal is refused beyond 4,300 digits)."""
    return hex(bits) if bits.bit_length() <= LITERAL_BITS else gen.name(bits, "_bits")


def _bit(k: int) -> str:
    """Source of the bit set of child `k` alone: computed when it is wide, not stored."""
    return hex(1 << k) if k < LITERAL_BITS else f"(1 << {k})"


def _parallel(node: Node, kids: tuple[Compiled, ...], slot: int, gen: Generator) -> Compiled:
    """The slot holds 1 | succeeded << 1 | failed << (n + 1), bit sets of the children
    that finished (they are not ticked again until the node completes). The thresholds
    are checked after every completed child; a RUNNING child changes no count, so it can
    meet a threshold only when that threshold is 0 (`degenerate`)."""
    n = len(kids)
    need_success = _threshold(node, "success_count", n)
    need_failure = _threshold(node, "failure_count", n)
    full = (1 << n) - 1
    degenerate = need_success == 0 or need_failure == 0  # completes after the first child
    unfinished_of = _halt_unfinished(kids, gen)
    unfinished = gen.name(unfinished_of, "_punf")
    halt_unfinished = f"{unfinished}(m, c, {_mask(full, gen)} & ~(succeeded | failed))"
    succeed = [f"if ns >= {need_success}:",
               f"    {gen.clear(slot)}",
               f"    {halt_unfinished}",
               f"    return {SUCCESS}"]
    fail = [f"if {n} - nf < {need_success} or nf == {need_failure}:",
            f"    {gen.clear(slot)}",
            f"    {halt_unfinished}",
            f"    return {FAILURE}"]
    prelude = [f"v = {gen.get(slot)}", f"succeeded = (v >> 1) & {_mask(full, gen)}",
               f"failed = v >> {n + 1}", "ns = succeeded.bit_count()",
               "nf = failed.bit_count()"]
    groups = []
    for k, kid in enumerate(kids):
        bit = _bit(k)
        group = [f"if not (succeeded | failed) & {bit}:"] + gen.tick_lines(kid, "    ")
        group += [f"    if s == {SUCCESS}:",
                  f"        succeeded |= {bit}",
                  "        ns += 1"]
        if not degenerate:  # only a success can meet the success threshold, and only a
            group += ["        " + line for line in succeed]  # failure the failure one
        group += [f"    elif s == {FAILURE}:",
                  f"        failed |= {bit}",
                  "        nf += 1"]
        if degenerate:  # a threshold of 0 is met after any child, RUNNING or not
            group += ["    " + line for line in succeed + fail]
        else:
            group += ["        " + line for line in fail]
        groups.append(group)
    # the finished children are kept in the slot (`carry`): a block of children leaves
    # them there for the next one
    tick, expr = gen.define_children(
        "_par", prelude, groups, [f"return {RUNNING}"],
        carry=[f"m[{slot}] = 1 | (succeeded << 1) | (failed << {n + 1})"])
    dense = gen.dense

    def halt(m, c) -> None:
        v = m[slot] if dense else m.get(slot, 0)
        if dense:
            m[slot] = 0
        else:
            m.pop(slot, None)
        unfinished_of(m, c, full & ~(((v >> 1) & full) | (v >> (n + 1))))
    return Compiled(tick, halt, slot, expr=expr)


def _loop_decorator(node: Node, kid: Compiled, slot: int, stop_on: int, port: str,
                    gen: Generator) -> Compiled:
    """RetryUntilSuccessful (stop_on SUCCESS) and Repeat (stop_on FAILURE): the slot holds
    (attempts so far << 1) | 1 while RUNNING (attempts are not counted when unbounded)."""
    limit = _int_port(node, port)
    forever = limit == -1
    exhausted = FAILURE if stop_on == SUCCESS else SUCCESS  # the looping status, when used up
    running = "1" if forever else "(count << 1) | 1"
    body = [] if forever else [f"count = {gen.get(slot)} >> 1"]
    body += ["while True:" if forever else f"while count < {limit}:",
             f"    r = {_was_running(kid, gen)}"] + gen.tick_lines(kid, "    ")
    body += [f"    if s == {RUNNING}:",
             f"        m[{slot}] = {running}",
             f"        return {RUNNING}",
             f"    if s == {stop_on}:",
             f"        {gen.clear(slot)}",
             f"        return {stop_on}"]
    if forever:
        body += ["    if not r:"]
    else:
        body += ["    count += 1", f"    if count < {limit} and not r:"]
    body += [f"        m[{slot}] = {running}  # BT.CPP's wake-up yield",
             f"        return {RUNNING}",
             gen.clear(slot),
             f"return {exhausted}"]
    tick, expr = gen.define("_loop", body)
    return Compiled(tick, _halt_all((kid,), slot, gen), slot, expr=expr)


_LOOP_PORTS = {"RetryUntilSuccessful": "num_attempts", "Repeat": "num_cycles"}


def _retry(node: Node, kids: tuple[Compiled, ...], slot: int, gen: Generator) -> Compiled:
    return _loop_decorator(node, kids[0], slot, SUCCESS, _LOOP_PORTS[node.kind], gen)


def _repeat(node: Node, kids: tuple[Compiled, ...], slot: int, gen: Generator) -> Compiled:
    return _loop_decorator(node, kids[0], slot, FAILURE, _LOOP_PORTS[node.kind], gen)


def _keep_running_until_failure(node: Node, kids: tuple[Compiled, ...], slot: int,
                                gen: Generator) -> Compiled:
    tick, expr = gen.define("_kruf", gen.tick_lines(kids[0]) + [f"if s == {FAILURE}:",
                                                               f"    {gen.clear(slot)}",
                                                               f"    return {FAILURE}",
                                                               f"m[{slot}] = 1",
                                                               f"return {RUNNING}"])
    return Compiled(tick, _halt_all(kids, slot, gen), slot, expr=expr)


_FLIP = (0, RUNNING, FAILURE, SUCCESS)
_FORCE_SUCCESS = (0, RUNNING, SUCCESS, SUCCESS)
_FORCE_FAILURE = (0, RUNNING, FAILURE, FAILURE)
_STATUS_MAPS = {"_FLIP": _FLIP, "_FORCE_SUCCESS": _FORCE_SUCCESS,
                "_FORCE_FAILURE": _FORCE_FAILURE}  # in every tree's namespace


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


def _mapping_decorator(table_name: str, test_map: str):
    """Decorators that only map the child's status share the child's slot and halt; a
    generated parent inlines them as a table lookup on the child's status."""
    table = _STATUS_MAPS[table_name]

    def build(node: Node, kids: tuple[Compiled, ...], gen: Generator) -> Compiled:
        kid = kids[0]
        if kid.test is not None:
            mapped = _TEST_MAPS[test_map](kid.test)
            if mapped is not None:
                return test_node(mapped)
        child = kid.tick

        def tick(m, c) -> int:
            return table[child(m, c)]
        if kid.lines is not None:  # an inlined leaf: map its status after it
            return Compiled(tick, kid.halt, kid.slot,
                            lines=kid.lines + (f"s = {table_name}[s]",))
        expr = f"{table_name}[{gen.call(kid)}]"
        if expr.count("[") > _MAX_INLINE_NESTING:  # Python's parser limits nesting
            expr = gen.define("_map", [f"return {expr}"])[1]
        return Compiled(tick, kid.halt, kid.slot, expr=expr)
    return build


_MAX_INLINE_NESTING = 32  # decorators inlined into one expression


def _constant(status: int):
    def build(node: Node, kids: tuple[Compiled, ...], gen: Generator) -> Compiled:
        return Compiled(lambda m, c: status, expr=str(status))
    return build


def _subtree(node: Node, kids: tuple[Compiled, ...], gen: Generator) -> Compiled:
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
    "Inverter": _mapping_decorator("_FLIP", "flip"),
    "ForceSuccess": _mapping_decorator("_FORCE_SUCCESS", "success"),
    "ForceFailure": _mapping_decorator("_FORCE_FAILURE", "failure"),
    "AlwaysSuccess": _constant(SUCCESS),
    "AlwaysFailure": _constant(FAILURE),
    "SubTree": _subtree,
}


@dataclass(frozen=True)
class Program:
    root: Compiled
    slots: int
    layout: MemoryLayout
    entry: Callable  # (memory, context) -> (status, memory'): one whole tick
    status_entry: Callable  # the same, with the status as a `Status`
    source: str = ""  # the generated functions (for reading and debugging)

    @property
    def initial_memory(self):
        return self.layout.initial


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
LAZY_DEPTH = 200  # deeper trees are compiled at once: a first call takes two frames a level
DEFERRED_DEPTH = 100  # deeper trees compile no subtree on first tick: that costs 2 more frames


LAZY_NODES = 64  # a subtree this large, with an action in it, is compiled when first ticked
LAZY_TREE_NODES = 5_000  # ... in a tree this large; smaller ones are compiled whole, as a
# deferred subtree costs a call on every tick (about 10 % of a 2,000-node tree's ticks)


@dataclass(frozen=True)
class _Size:
    """What compiling a subtree allocates, and how big and deep it is."""

    nodes: int
    slots: int  # one per stateful control node and per domain action leaf
    leaves: int  # domain leaves (conditions and actions)
    actions: int  # domain action leaves
    depth: int
    frames: int  # stack frames a tick takes down its deepest path: a level and its blocks


def _block_levels(children: int) -> int:
    """How many levels of block functions a node of `children` children is ticked through
    (`codegen.Generator.define_children`)."""
    levels = 0
    while children > BLOCK_CHILDREN:
        children = -(-children // BLOCK_CHILDREN)
        levels += 1
    return levels


def _check_node(node: Node) -> None:
    """The checks compiling `node` would make, made before anything is compiled."""
    if node.kind not in BUILTINS:
        if node.children or node.category not in (Category.CONDITION, Category.ACTION):
            raise InputError(f"unknown node kind {node.kind}")
        return
    _check_shape(node)
    if node.kind == "Parallel":
        for key in ("success_count", "failure_count"):
            _threshold(node, key, len(node.children))
    elif node.kind in _LOOP_PORTS:
        _int_port(node, _LOOP_PORTS[node.kind])


def _sizes(tree: Node) -> dict[int, _Size]:
    """The `_Size` of every subtree, by node identity: each node once, however often it is
    shared (a SubTree definition is one Node, referred to many times), without recursion."""
    sizes: dict[int, _Size] = {}
    stack: list[tuple[Node, bool]] = [(tree, False)]
    while stack:
        node, children_done = stack.pop()
        if id(node) in sizes:
            continue
        if not children_done:
            _check_node(node)
            stack.append((node, True))
            stack.extend((c, False) for c in node.children if id(c) not in sizes)
            continue
        domain = node.kind not in BUILTINS
        action = domain and node.category is Category.ACTION
        nodes, slots = 1, int(action or node.kind in _STATEFUL)
        leaves, actions, depth, frames = int(domain), int(action), 0, 0
        for child in node.children:
            size = sizes[id(child)]
            nodes += size.nodes
            slots += size.slots
            leaves += size.leaves
            actions += size.actions
            depth = max(depth, size.depth)
            frames = max(frames, size.frames)
        sizes[id(node)] = _Size(nodes, slots, leaves, actions, depth + 1,
                                frames + 1 + _block_levels(len(node.children)))
    return sizes


def _register_leaves(tree: Node, binding: LeafBinding) -> list:
    """`binding.register` for every domain leaf of `tree`, in pre-order, with the memory
    slots compiling would allocate (pre-order: a node's before its children's)."""
    registered = []
    slot = 0
    stack = [tree]
    while stack:
        node = stack.pop()
        if node.kind not in BUILTINS:
            if node.category is Category.ACTION:
                registered.append(binding.register(node, slot))
                slot += 1
            else:
                registered.append(binding.register(node, None))
            continue
        if node.kind in _STATEFUL:
            slot += 1
        stack.extend(reversed(node.children))
    return registered


def compile_program(tree: Node, binding: LeafBinding, dense: bool | None = None,
                    deadline: float | None = None, lazy_nodes: int | None = None) -> Program:
    """Compile `tree`'s control structure, with leaves from `binding`. `dense` chooses the
    memory layout (default: dense for small trees, see `codegen`); both behave the same.

    Every node is checked and every leaf registered with the binding first (bad input is
    refused before anything runs), in time proportional to the tree. A subtree of at least
    `lazy_nodes` nodes with an action in it is compiled when it is first ticked (or
    halted): a search that ticks a small part of a large tree compiles only that part.
    `lazy_nodes` None: LAZY_NODES in trees of LAZY_TREE_NODES nodes or more, else never.
    LimitReached at `deadline` (time.monotonic()): a large tree takes seconds to compile."""
    with collector_paused():  # closures and source lines by the hundred thousand
        sizes = _sizes(tree)
        total = sizes[id(tree)]
        if lazy_nodes is None:
            lazy_nodes = LAZY_NODES if total.nodes >= LAZY_TREE_NODES else total.nodes + 1
        if total.depth > MAX_DEPTH:
            raise InputError(f"the tree is nested deeper than {MAX_DEPTH} levels")
        registered = _register_leaves(tree, binding)
        dense = is_dense(total.slots) if dense is None else dense
        # Block functions cost frames: they are used where the deepest path, blocks
        # counted, stays within MAX_DEPTH frames; the frames of first calls (lazy
        # functions, deferred subtrees) are spent where it stays within fewer.
        blocks = total.frames <= MAX_DEPTH
        frames = total.frames if blocks else total.depth
        gen = Generator(dense, _STATUS_MAPS, lazy=frames <= LAZY_DEPTH, deadline=deadline,
                        blocks=blocks)
        defer = frames <= DEFERRED_DEPTH
        built = [0]

        def build(node: Node, at: list[int]) -> Compiled:
            """Compile `node`; `at` is [its first leaf's number, its first slot]."""
            built[0] += 1
            if deadline is not None and not built[0] & 0x3FF and time.monotonic() > deadline:
                raise LimitReached(f"limit reached: `timeout` ran out while compiling the "
                                   f"tree (after {built[0]:,} of its nodes)", "timeout")
            if node.kind not in BUILTINS:
                at[0] += 1
                if node.category is Category.ACTION:
                    at[1] += 1
                return binding.leaf(node, registered[at[0] - 1], gen)
            stateful = node.kind in _STATEFUL
            slot = at[1]  # pre-order slot numbering: deterministic
            at[1] += stateful
            kids = []
            for kid in node.children:  # a loop, not a generator: one frame less a level
                size = sizes[id(kid)]
                if not defer or size.nodes < lazy_nodes or not size.actions:
                    kids.append(build(kid, at))
                    continue
                first = list(at)
                at[0] += size.leaves
                at[1] += size.slots
                kids.append(_deferred(partial(build, kid, first), first[1], gen))
            if stateful:
                return _STATEFUL[node.kind](node, tuple(kids), slot, gen)
            return _STATELESS[node.kind](node, tuple(kids), gen)

        root = build(tree, [0, 0])
    layout = MemoryLayout(total.slots, gen.dense)
    return Program(root, total.slots, layout, gen.entry(root), gen.entry(root, _STATUSES),
                   gen.source)


def _deferred(make: Callable[[], Compiled], slot: int, gen: Generator) -> Compiled:
    """A subtree compiled (by `make`) when it is first ticked or halted. It has an action,
    so it is no world test, and its RUNNING bit is in its first slot in pre-order (its
    root's, or that of the node a decorator chain ends in), as when compiled at once."""
    made: list[Compiled] = []

    def compiled() -> Compiled:
        if not made:
            with collector_paused():
                made.append(make())
        return made[0]

    tick, expr, force = gen.deferred("_sub", lambda: gen.tick_lines(compiled()) + ["return s"])

    def halt(m, c) -> None:
        force()
        inner = made[0].halt
        if inner is not None:
            inner(m, c)
    return Compiled(tick, halt, slot, expr=expr)
