"""Python source generation for compiled trees, and the layout of tree memory.

`control` compiles the tick of every control node to a small Python function, specialised
to that node: slot numbers, masks and thresholds are literals, loops over children are
unrolled, world tests and status-mapping decorators are inlined into the parent (this
removes most of the interpretation overhead of generic closures: ticks 1.3-1.8x faster).
Leaves and halts stay closures (a leaf may also offer `lines` that its parent inlines, as
the scripted leaves do). The functions of one tree live in one namespace (a
`Generator`), where every other value they need (a leaf's closure, a halt function) is
bound to a fresh name; each function is compiled when it is first called.

Memory layout. A tree's memory has one int slot per stateful node, 0 when fresh. Between
ticks it is a canonical, hashable value (`Memory`); during a tick it is mutable:
- *dense* (trees with at most `DENSE_LIMIT` slots): a tuple of every slot, a list during
  the tick; copying a short tuple in and out is cheaper than any sparse structure;
- *sparse* (larger trees): the sorted tuple of the (slot, value) pairs whose value is not 0
  (a fresh memory is `()`), a dict during the tick, read with `m.get(slot, 0)`. A tick
  then costs in proportion to the nodes it ticks and the nodes that are RUNNING, not to
  the size of the tree (copying a dense tuple of every slot dominated large trees).
Only reading a slot and resetting it to 0 differ between the two (`Generator.get`,
`Generator.clear`: a sparse memory never holds a 0, so that freezing it is one sort).
"""

from __future__ import annotations

import gc
import time
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

from btsynth.errors import LimitReached

DENSE_LIMIT = 64  # measured: below this many slots, a dense tuple is copied faster
BLOCK_CHILDREN = 256  # a wider node ticks its children through block functions of this many

Memory = tuple  # dense: one int per slot; sparse: sorted (slot, value) pairs, value != 0


@contextmanager
def collector_paused() -> Iterator[None]:
    """Pause Python's cyclic garbage collector while a tree is read or compiled, or a
    search builds its graph.

    These allocate millions of small objects and free none of them until they end, so the
    collector's passes find nothing to collect and only cost time (10-15% of a
    verification on blocksworld with 7 blocks; more than half of compiling a tree of
    100,000 nodes). The collector is switched back on (if it was on) however they end."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


def _freeze_sparse(m: dict[int, int]) -> Memory:
    return tuple(sorted(m.items()))  # the generated code never stores a 0 (`clear`)


@dataclass(frozen=True)
class MemoryLayout:
    """How one compiled tree stores its memory (see the module docstring)."""

    slots: int
    dense: bool

    @property
    def initial(self) -> Memory:
        return (0,) * self.slots if self.dense else ()

    def thaw(self, memory: Memory) -> list[int] | dict[int, int]:
        """The mutable form of `memory`, for one tick."""
        return list(memory) if self.dense else dict(memory)

    def freeze(self, m) -> Memory:
        """The canonical form of a mutable memory."""
        return tuple(m) if self.dense else _freeze_sparse(m)

    def read(self, memory: Memory, slot: int) -> int:
        """One slot of a frozen memory (for inspection, not for ticking)."""
        if self.dense:
            return memory[slot]
        for s, value in memory:
            if s == slot:
                return value
        return 0


def is_dense(slots: int) -> bool:
    return slots <= DENSE_LIMIT


class Generator:
    """The namespace of one tree's generated functions."""

    def __init__(self, dense: bool, constants: Mapping[str, object], lazy: bool = True,
                 deadline: float | None = None, blocks: bool = True) -> None:
        self.dense = dense
        self.lazy = lazy  # compile each function on its first call (see `define`)
        self.blocks = blocks  # split wide nodes into block functions (`define_children`)
        self.deadline = deadline  # time.monotonic() after which no function is compiled
        self.namespace: dict[str, object] = dict(constants)
        # id(value) -> (its name in the namespace, the value: held, so that its id is not
        # reused by another object while the tree is compiled)
        self.names: dict[int, tuple[str, object]] = {}
        self.sources: list[str] = []

    def check_deadline(self) -> None:
        """LimitReached once the deadline has passed: compiling a function on its first call
        draws on the budget of the command that ticks it (a first tick of a large tree
        compiles thousands of them)."""
        if self.deadline is not None and time.monotonic() > self.deadline:
            raise LimitReached("limit reached: `timeout` ran out while compiling the tree "
                               "(in its first ticks)", "timeout")

    def get(self, slot: int) -> str:
        """Source that reads memory slot `slot` of the mutable memory `m`."""
        return f"m[{slot}]" if self.dense else f"m.get({slot}, 0)"

    def clear(self, slot: int) -> str:
        """Source that resets slot `slot` to 0 (a sparse memory drops it: it holds no 0)."""
        return f"m[{slot}] = 0" if self.dense else f"m.pop({slot}, None)"

    def put(self, slot: int, value: int) -> str:
        """Source that sets slot `slot` to the constant `value`."""
        return f"m[{slot}] = {value}" if value else self.clear(slot)

    def name(self, value: object, prefix: str) -> str:
        """The name of `value` in the namespace (bound once per value)."""
        key = id(value)
        known = self.names.get(key)
        if known is not None:
            return known[0]
        name = f"{prefix}{len(self.namespace)}"
        self.names[key] = (name, value)
        self.namespace[name] = value
        return name

    def call(self, kid) -> str:
        """An expression that ticks the compiled subtree `kid` (its `expr`, else a call)."""
        if kid.expr is not None:
            return kid.expr
        return f"{self.name(kid.tick, '_t')}(m, c)"

    def tick_lines(self, kid, pad: str = "") -> list[str]:
        """Statements that tick `kid` and leave its status in `s`: the subtree's own
        `lines` when it has them (a leaf inlined into its parent), else `s = call`."""
        lines = kid.lines if kid.lines is not None else (f"s = {self.call(kid)}",)
        return [pad + line for line in lines]

    def define(self, prefix: str, body: list[str], params: str = "m, c",
               eager: bool = False) -> tuple[Callable, str]:
        """Define `def NAME(params):` with `body` (lines indented one level); returns the
        function and the expression that calls it.

        Compiling Python source is the dearest part of compiling a tree (about 0.1 ms a
        function), and a verification from the initial state may tick a small part of a
        large tree. So the source is compiled when the function is first called: until
        then NAME is bound to a stand-in that compiles it, rebinds NAME to the compiled
        function and calls that. Generated code calls functions by name, so later calls go
        straight to the compiled function; `eager` compiles at once (for a function that
        is also held as an object, such as the entry). A first call through the stand-in
        costs one more stack frame, so very deep trees are compiled eagerly (`lazy`)."""
        name = f"{prefix}{len(self.namespace)}"
        lines = [f"def {name}({params}):"] + ["    " + line for line in body or ["pass"]]
        source = "\n".join(lines) + "\n"
        self.sources.append(source)
        if eager or not self.lazy:
            exec(compile(source, f"<tree {name}>", "exec"), self.namespace)
        else:
            self._stand_in(name, lambda: source)
        function: Callable = self.namespace[name]  # type: ignore[assignment]
        self.names[id(function)] = (name, function)
        return function, f"{name}({params})"

    def _stand_in(self, name: str, make_source: Callable[[], str]
                  ) -> tuple[Callable, Callable[[], Callable]]:
        """Bind NAME to a stand-in that, on its first call, compiles `make_source()` (on the
        deadline), which rebinds NAME, and calls the compiled function. Returns the stand-in
        and `force()`, which compiles without calling and returns the compiled function."""
        namespace = self.namespace

        def force() -> Callable:
            function: Any = namespace[name]
            if function is stand_in:
                self.check_deadline()
                exec(compile(make_source(), f"<tree {name}>", "exec"), namespace)
                function = namespace[name]
            return function

        def stand_in(*args):
            return force()(*args)

        namespace[name] = stand_in
        return stand_in, force

    def define_children(self, prefix: str, prelude: list[str], groups: list[list[str]],
                        epilogue: list[str], carry: list[str] | None = None
                        ) -> tuple[Callable, str]:
        """Define a node's tick `def NAME(m, c):` from `prelude`, one group of statements
        per child (each returns a status or falls through to the next), `carry` and
        `epilogue`.

        Python compiles one huge function in time and memory that grow faster than its
        size (a ReactiveFallback of 20,000 children: seconds and 500 MB, in one call no
        deadline can interrupt). So with `blocks`, the groups of a node with more than
        BLOCK_CHILDREN children go into block functions of BLOCK_CHILDREN groups, each
        starting with `prelude` (which reads memory into locals), ending with `carry`
        (which writes the locals the groups changed back to memory, for the next block's
        `prelude` to read) and returning None to go on, and blocks of blocks above them;
        each block is one more stack frame. `epilogue` reads no local of `prelude`."""
        carry = carry or []
        while self.blocks and len(groups) > BLOCK_CHILDREN:
            calls = []
            for start in range(0, len(groups), BLOCK_CHILDREN):
                block = [line for group in groups[start:start + BLOCK_CHILDREN]
                         for line in group]
                _, call = self.define(prefix + "_block",
                                      prelude + block + carry + ["return None"])
                calls.append([f"s = {call}", "if s is not None:", "    return s"])
            groups, prelude, carry = calls, [], []
        return self.define(prefix, prelude + [line for group in groups for line in group]
                           + carry + epilogue)

    def deferred(self, prefix: str, make_body: Callable[[], list[str]]
                 ) -> tuple[Callable, str, Callable[[], Callable]]:
        """Define `def NAME(m, c):` whose body `make_body()` is only made when NAME is
        first called (or `force`d): a large subtree is compiled when it is first ticked, so
        a search that ticks a small part of a large tree compiles only that part. Returns
        the stand-in function, the expression that calls it, and `force()`, which makes
        and compiles the body without calling it (and returns the compiled function)."""
        name = f"{prefix}{len(self.namespace)}"

        def make_source() -> str:
            lines = [f"def {name}(m, c):"] + ["    " + line for line in make_body()]
            source = "\n".join(lines) + "\n"
            self.sources.append(source)
            return source

        stand_in, force = self._stand_in(name, make_source)
        self.names[id(stand_in)] = (name, stand_in)
        return stand_in, f"{name}(m, c)", force

    def entry(self, root, statuses: tuple | None = None) -> Callable:
        """`entry(memory, c) -> (status, memory')`: thaw, tick the compiled `root`, freeze;
        with `statuses`, the status returned is `statuses[status]`."""
        status = f"{self.name(statuses, '_statuses')}[s]" if statuses is not None else "s"
        if self.dense:
            body = ["m = list(memory)"] + self.tick_lines(root) + [f"return {status}, tuple(m)"]
        else:
            body = ["m = dict(memory)"] + self.tick_lines(root) + [
                f"return {status}, tuple(sorted(m.items()))"]
        function, _ = self.define("_entry", body, "memory, c", eager=True)
        return function

    @property
    def source(self) -> str:
        return "\n".join(self.sources)
