"""The one implementation of BehaviorTree.CPP v4 control-node semantics (DESIGN §4).

A tree is compiled once into closures over a memory of int slots, one slot per stateful
node (numbered in pre-order), 0 when fresh. Bit 0 of a slot is "this node's status is
RUNNING"; the higher bits hold the node's own state (current child, Parallel results, retry
count, action progress).

Memory is *sparse*: between ticks it is a `Memory`, the sorted tuple of the (slot, value)
pairs whose value is not 0 (a fresh tree's memory is `()`); during a tick it is a dict
(`thaw`), read with `m.get(slot, 0)`, and `freeze` turns it back. A tick therefore costs
in proportion to the nodes it ticks and the nodes that are RUNNING, not to the size of the
tree (a dense tuple of every slot, copied in and out of each tick, dominated the tick time
of large trees). Leaves come from a *binding* (scripted statuses for the differential test, or the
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
RetryUntilSuccessful(-1)/Repeat(-1) are not kept, and zero slots are left out).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Protocol

from btsynth.bt.nodes import BUILTINS, Category, Node
from btsynth.errors import InputError

RUNNING, SUCCESS, FAILURE = 1, 2, 3

TickFn = Callable[[dict, object], int]
HaltFn = Callable[[dict, object], None]

Memory = tuple[tuple[int, int], ...]  # sorted (slot, value) pairs, value != 0
FRESH_MEMORY: Memory = ()


def thaw(memory: Memory) -> dict[int, int]:
    """The mutable form of a memory, for one tick."""
    return dict(memory)


def freeze(m: dict[int, int]) -> Memory:
    """The canonical form of a mutable memory: its non-zero slots, sorted by slot."""
    items = [item for item in m.items() if item[1]]
    items.sort()
    return tuple(items)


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
    over the names of the program's namespace (`_Generator`), so that a generated parent
    can inline it; `any_of`, when set, says the subtree is a pure world test that holds iff
    one of these tests holds (a parent inlines it as a boolean condition)."""

    tick: TickFn
    halt: HaltFn | None = None
    slot: int | None = None  # bit 0 of memory[slot] says "RUNNING"; None: never RUNNING
    test: Test | None = None  # set when the subtree is a side-effect-free world test
    expr: str | None = None
    any_of: tuple[Test, ...] | None = None


def test_node(test: Test) -> Compiled:
    """A compiled world test (used by bindings for condition leaves)."""
    pos, neg = test
    mask = read_mask((test,))

    def tick(m: dict, c) -> int:
        w = c.world
        c.reads |= mask
        return SUCCESS if w & pos == pos and not w & neg else FAILURE
    return Compiled(tick, test=test, any_of=(test,))


def _any_test(tests: tuple[Test, ...]) -> Compiled:
    mask = read_mask(tests)

    def tick(m: dict, c) -> int:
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


def _condition_source(tests: tuple[Test, ...], w: str) -> str:
    """Python source, in parentheses, of "one of `tests` holds" on the world state `w`."""
    return "(" + " or ".join(f"({_test_source(t, w)})" for t in tests) + ")"


def _read_source(tests: tuple[Test, ...]) -> list[str]:
    """Generated lines that load the world into `w` and record what `tests` look at."""
    mask = read_mask(tests)
    return ["w = c.world"] + ([f"c.reads |= {mask}"] if mask else [])


class _Generator:
    """The namespace of one program's generated tick functions.

    Control nodes whose cost is dominated by interpretation overhead (Sequence, Fallback,
    their reactive forms) are compiled to Python source specialised to their children: the
    loop over children unrolled, slot numbers and masks as literals, world tests and
    status-mapping decorators inlined. Every other value a generated function needs (a
    child's tick closure, a halt table) is bound to a fresh name here."""

    def __init__(self) -> None:
        self.namespace: dict[str, object] = {"_FLIP": _FLIP, "_FORCE_SUCCESS": _FORCE_SUCCESS,
                                             "_FORCE_FAILURE": _FORCE_FAILURE}
        self.sources: list[str] = []

    def bind(self, value: object, prefix: str) -> str:
        name = f"{prefix}{len(self.namespace)}"
        self.namespace[name] = value
        return name

    def call(self, kid: Compiled) -> str:
        """An expression that ticks `kid`."""
        if kid.expr is not None:
            return kid.expr
        return f"{self.bind(kid.tick, '_t')}(m, c)"

    def define(self, prefix: str, body: list[str]) -> tuple[TickFn, str]:
        """Define `def NAME(m, c):` with `body` (lines indented by one level)."""
        name = f"{prefix}{len(self.namespace)}"
        source = "\n".join([f"def {name}(m, c):"] + ["    " + line for line in body]) + "\n"
        exec(compile(source, f"<tree {name}>", "exec"), self.namespace)
        self.sources.append(source)
        return self.namespace[name], f"{name}(m, c)"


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

    def halt(m: dict, c) -> None:
        m[slot] = m.get(slot, 0) & keep_mask
        for s, h in runnable:
            if m.get(s, 0) & 1:
                h(m, c)
    return halt


def _halt_indexed(kids: tuple[Compiled, ...], slot: int, keep_mask: int = 0) -> HaltFn:
    """Halt for nodes with at most one RUNNING child, whose index is memory[slot] >> 1."""
    halts = tuple((k.slot, k.halt) if k.slot is not None and k.halt is not None else None
                  for k in kids)
    n = len(halts)

    def halt(m: dict, c) -> None:
        i = m.get(slot, 0) >> 1
        m[slot] = m.get(slot, 0) & keep_mask
        entry = halts[i] if i < n else None
        if entry is not None and m.get(entry[0], 0) & 1:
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


def _can_run(kid: Compiled) -> bool:
    return kid.slot is not None


def _chain(kids: tuple[Compiled, ...], slot: int, go_on: int, gen: _Generator) -> Compiled:
    """Sequence (go_on = SUCCESS) and Fallback (go_on = FAILURE), as generated source.

    The slot holds (i << 1) | 1 while child i is RUNNING, else 0; the next tick resumes at
    child i. Child k is guarded by `if i <= k` only when a later child can be RUNNING."""
    kids = _group_tests(kids, conjunctive=go_on == SUCCESS)
    if len(kids) == 1 and kids[0].test is not None:
        return kids[0]  # only tests: the node is a test itself (its slot stays 0)
    stop = FAILURE if go_on == SUCCESS else SUCCESS  # the status that ends the node early
    last = max((k for k, kid in enumerate(kids) if _can_run(kid)), default=0)
    body = [f"i = m.get({slot}, 0) >> 1"] if last > 0 else []
    for k, kid in enumerate(kids):
        pad = ""
        if k < last:
            body.append(f"if i <= {k}:")
            pad = "    "
        if kid.any_of is not None:
            holds = _condition_source(kid.any_of, "w")
            body += [pad + line for line in _read_source(kid.any_of)]
            body += [pad + (f"if {holds}:" if stop == SUCCESS else f"if not {holds}:"),
                     pad + f"    m[{slot}] = 0",
                     pad + f"    return {stop}"]
            continue
        body += [pad + f"s = {gen.call(kid)}",
                 pad + f"if s != {go_on}:",
                 pad + f"    if s == {RUNNING}:",
                 pad + f"        m[{slot}] = {(k << 1) | 1}",
                 pad + f"        return {RUNNING}",
                 pad + f"    m[{slot}] = 0",
                 pad + "    return s"]
    body += [f"m[{slot}] = 0", f"return {go_on}"]
    tick, expr = gen.define("_seq" if go_on == SUCCESS else "_fb", body)
    return Compiled(tick, _halt_indexed(kids, slot), slot, expr=expr)


def _sequence(node: Node, kids: tuple[Compiled, ...], slot: int, gen: _Generator) -> Compiled:
    return _chain(kids, slot, SUCCESS, gen)


def _fallback(node: Node, kids: tuple[Compiled, ...], slot: int, gen: _Generator) -> Compiled:
    return _chain(kids, slot, FAILURE, gen)


def _running_probe(kid: Compiled) -> Callable[[dict], int]:
    if kid.slot is None:
        return lambda m: 0
    s = kid.slot
    return lambda m: m.get(s, 0) & 1


def _sequence_with_memory(node: Node, kids: tuple[Compiled, ...], slot: int,
                          gen: _Generator) -> Compiled:
    ticks = tuple(k.tick for k in kids)
    probes = tuple(_running_probe(k) for k in kids)
    n = len(ticks)

    def tick(m: dict, c) -> int:
        i = m.get(slot, 0) >> 1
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


def _reactive(kids: tuple[Compiled, ...], slot: int, go_on: int, gen: _Generator) -> Compiled:
    """ReactiveSequence (go_on = SUCCESS) and ReactiveFallback (go_on = FAILURE).

    At most one child is RUNNING between ticks (the others were halted), so the slot keeps
    its index r: (r << 1) | 1 while RUNNING, 0 otherwise. Generated source: every child is
    ticked in order (world tests inline); when child k returns something other than
    `go_on`, the RUNNING child r > k (not ticked this time) is halted and the node returns.
    The slot is only read then, and only if a child right of k can be RUNNING: a tick that
    passes through the node costs no memory access.
    """
    kids = _group_tests(kids, conjunctive=go_on == SUCCESS)
    if len(kids) == 1 and kids[0].test is not None:
        return kids[0]  # only tests: the node is a test itself (its slot stays 0)
    halts = gen.bind(tuple(k.halt for k in kids), "_h")
    last = max((k for k, kid in enumerate(kids) if _can_run(kid)), default=-1)
    body = []
    for k, kid in enumerate(kids):
        halt_right = [f"    r = m.get({slot}, 0) >> 1",  # 0 also when nothing is RUNNING
                      f"    if r > {k}:",
                      f"        {halts}[r](m, c)"] if last > k else []
        if kid.any_of is not None:
            holds = _condition_source(kid.any_of, "w")
            stop = SUCCESS if go_on == FAILURE else FAILURE  # the status of a stopping test
            body += _read_source(kid.any_of)
            body += [f"if {holds}:" if stop == SUCCESS else f"if not {holds}:"]
            body += halt_right + [f"    m[{slot}] = 0", f"    return {stop}"]
            continue
        body += [f"s = {gen.call(kid)}", f"if s != {go_on}:"] + halt_right
        body += [f"    m[{slot}] = {(k << 1) | 1} if s == {RUNNING} else 0", "    return s"]
    body += [f"m[{slot}] = 0", f"return {go_on}"]
    tick, expr = gen.define("_rseq" if go_on == SUCCESS else "_rfb", body)
    return Compiled(tick, _halt_indexed(kids, slot), slot, expr=expr)


def _reactive_sequence(node: Node, kids: tuple[Compiled, ...], slot: int,
                       gen: _Generator) -> Compiled:
    return _reactive(kids, slot, SUCCESS, gen)


def _reactive_fallback(node: Node, kids: tuple[Compiled, ...], slot: int,
                       gen: _Generator) -> Compiled:
    return _reactive(kids, slot, FAILURE, gen)


def _threshold(node: Node, key: str, n: int) -> int:
    value = _int_port(node, key)
    threshold = n + 1 + value if value < 0 else value
    if threshold < 0 or threshold > n:
        raise InputError(f"Parallel {node.name or ''}: {key}={value} does not fit "
                         f"{n} children")
    return threshold


def _parallel(node: Node, kids: tuple[Compiled, ...], slot: int,
              gen: _Generator) -> Compiled:
    ticks = tuple(k.tick for k in kids)
    halts = tuple((k.slot, k.halt) if k.slot is not None and k.halt is not None else None
                  for k in kids)
    n = len(ticks)
    need_success = _threshold(node, "success_count", n)
    need_failure = _threshold(node, "failure_count", n)
    full = (1 << n) - 1
    degenerate = need_success == 0 or need_failure == 0  # completes after the first child

    def halt_unfinished(m: dict, c, unfinished: int) -> None:
        """Halt, in child order, the RUNNING children among the `unfinished` bit set."""
        while unfinished:
            low = unfinished & -unfinished
            unfinished ^= low
            entry = halts[low.bit_length() - 1]
            if entry is not None and m.get(entry[0], 0) & 1:
                entry[1](m, c)

    def tick(m: dict, c) -> int:
        v = m.get(slot, 0)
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

    def halt(m: dict, c) -> None:
        v = m.get(slot, 0)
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

    def tick(m: dict, c) -> int:
        count = m.get(slot, 0) >> 1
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


def _retry(node: Node, kids: tuple[Compiled, ...], slot: int,
           gen: _Generator) -> Compiled:
    return _loop_decorator(node, kids[0], slot, SUCCESS, "num_attempts")


def _repeat(node: Node, kids: tuple[Compiled, ...], slot: int,
            gen: _Generator) -> Compiled:
    return _loop_decorator(node, kids[0], slot, FAILURE, "num_cycles")


def _keep_running_until_failure(node: Node, kids: tuple[Compiled, ...], slot: int,
                                gen: _Generator) -> Compiled:
    child = kids[0].tick

    def tick(m: dict, c) -> int:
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


def _mapping_decorator(table_name: str, test_map: str):
    """Decorators that only map the child's status share the child's slot and halt; a
    generated parent inlines them as a table lookup on the child's status."""
    table = globals()[table_name]

    def build(node: Node, kids: tuple[Compiled, ...], gen: _Generator) -> Compiled:
        kid = kids[0]
        if kid.test is not None:
            mapped = _TEST_MAPS[test_map](kid.test)
            if mapped is not None:
                return test_node(mapped)
        child = kid.tick

        def tick(m: dict, c) -> int:
            return table[child(m, c)]
        return Compiled(tick, kid.halt, kid.slot, expr=f"{table_name}[{gen.call(kid)}]")
    return build


def _constant(status: int):
    def build(node: Node, kids: tuple[Compiled, ...], gen: _Generator) -> Compiled:
        return Compiled(lambda m, c: status, expr=str(status))
    return build


def _subtree(node: Node, kids: tuple[Compiled, ...], gen: _Generator) -> Compiled:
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
    source: str = ""  # the generated tick functions (for reading and debugging)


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
    gen = _Generator()

    def build(node: Node) -> Compiled:
        if node.kind not in BUILTINS:
            if node.children or node.category not in (Category.CONDITION, Category.ACTION):
                raise InputError(f"unknown node kind {node.kind}")
            return binding.leaf(node, allocate)
        _check_shape(node)
        if node.kind in _STATELESS:
            return _STATELESS[node.kind](node, tuple(build(c) for c in node.children), gen)
        slot = allocate()  # pre-order slot numbering: deterministic
        kids = tuple(build(c) for c in node.children)
        return _STATEFUL[node.kind](node, kids, slot, gen)

    root = build(tree)
    return Program(root, allocate.count, "\n".join(gen.sources))


def supported_kinds() -> tuple[str, ...]:
    return tuple(sorted(set(_STATEFUL) | set(_STATELESS)))
