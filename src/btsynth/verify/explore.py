"""The closed-loop configuration graph of one tree in one world (docs/design.md §6).

A configuration is (world state, tree memory). Its edges are ticks, one per combination of
outcomes of the actions that complete during the tick (found by re-running the tick with a
replaying `choose`, depth first over the choice points), and disturbances (between two ticks
at most one fires). The search is breadth first, so parent pointers give shortest runs.

To be exact about "at most one disturbance between two ticks", the search runs over *nodes*
(configuration, flag): flag 1 means "reached by a tick, a disturbance may fire now", flag 0
"reached by a disturbance or a start, the next event is a tick". Verdicts only ever look at
configurations; the flag only keeps impossible runs (two disturbances in a row) out of R.

Tick memo. A tick depends on the memory and only on the world bits it reads (its tests, its
actions' preconditions) and writes (its effects): from any world that agrees on those bits,
the same choices take the same path to the same status and memory, and flip the same bits
(see `Executable.tick_reads`). So the outcomes of a tick are stored per memory under
(read bits, world & read bits), as (label, status, flipped bits, new memory id), and a
configuration whose memory and world match a stored entry does not tick at all. Per memory
the distinct read masks are tried most recently used first. On blocksworld from all
states, 8,565 configurations (6 blocks) need 548 ticks, 90,278 (7 blocks) need 2,684.
Executables without `tick_reads` (test doubles) are ticked for every configuration.

Storage is compact: memories are interned (one id per distinct memory), a configuration is an
int key `memory_id << n_atoms | world` mapped to a dense id, and everything per
configuration or per edge lives in `array('i')` columns. Measured with tracemalloc on
blocksworld from all states (6 blocks: 8,565 configurations; 7 blocks: 90,278), the graph
keeps 160-225 bytes per configuration, with a peak of 325-390 bytes per configuration
during the search (dictionary growth); the key dictionary and the world ints dominate.
"""

from __future__ import annotations

import time
from array import array
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import NamedTuple, cast

from btsynth.bt.nodes import Status
from btsynth.errors import LimitReached
from btsynth.progress import Progress, Step

NO_PARENT = -1
UNSEEN = -2
PROGRESS_EVERY = 0x10000  # configurations between two progress reports (65,536)


class _Replay:
    """A `choose` that replays a prefix of choices, then takes outcome 0, recording all."""

    __slots__ = ("prefix", "made", "sizes")

    def __init__(self) -> None:
        self.prefix: list[int] = []
        self.made: list[int] = []
        self.sizes: list[int] = []

    def choose(self, action: int, n_outcomes: int) -> int:
        k = len(self.made)
        choice = self.prefix[k] if k < len(self.prefix) else 0
        self.made.append(choice)
        self.sizes.append(n_outcomes)
        return choice


def _choice_runs(run: Callable[[Callable[[int, int], int]], tuple], replay: _Replay
                 ) -> list[tuple[tuple[int, ...], tuple]]:
    """[(choices, run(choose))] for every combination of choices `run` can make, depth
    first (the last choice point varies fastest)."""
    replay.prefix = []
    choose = replay.choose
    results = []
    while True:
        made: list[int] = []
        sizes: list[int] = []
        replay.made, replay.sizes = made, sizes
        result = run(choose)
        results.append((tuple(made), result))
        j = len(made) - 1
        while j >= 0 and made[j] + 1 >= sizes[j]:
            j -= 1
        if j < 0:
            return results
        replay.prefix = made[:j] + [made[j] + 1]


def tick_outcomes(tick: Callable, world: int, memory, replay: _Replay | None = None
                  ) -> list[tuple[tuple[int, ...], Status, int, object]]:
    """Every (choices, status, world', memory') one tick from (world, memory) can produce.

    `replay` may be passed in to be reused across calls (it is reset here)."""
    runs = _choice_runs(lambda choose: tick(world, memory, choose),
                        _Replay() if replay is None else replay)
    return [(choices, status, after, after_memory)
            for choices, (status, after, after_memory) in runs]


def replay_choices(choices: tuple[int, ...]) -> Callable[[int, int], int]:
    """A `choose` that returns `choices` in order (for re-running one recorded tick)."""
    remaining = list(choices)

    def choose(action: int, n_outcomes: int) -> int:
        if not remaining:
            raise ValueError("the recorded tick made fewer choices than this one asks for")
        choice = remaining.pop(0)
        if not 0 <= choice < n_outcomes:
            raise ValueError(f"recorded outcome {choice} out of range for {n_outcomes} outcomes")
        return choice
    return choose


class Terminal(NamedTuple):
    """Where a tick that ends the mission leads: root status and the final world.

    (An immutable record like a frozen dataclass, but one the search can create cheaply:
    `--from all` may end tens of thousands of runs on their first tick.)"""

    status: Status
    world: int


_STATUS = tuple(Status)  # int status -> Status


@dataclass(frozen=True)
class ConfigGraph:
    """R with its edges. Tick targets >= 0 are configurations, < 0 are terminals `-1 - t`."""

    world: list[int]                 # world of configuration c
    memory_id: array                 # interned memory id of configuration c
    memories: tuple                  # memory id -> memory
    starts: tuple[int, ...]          # start configurations (node flag 0)
    tick_first: array                # first tick edge of c (index into tick_target)
    tick_count: array
    tick_target: array
    tick_label: array                # index into `labels`: the choices of that tick
    dist_first: array
    dist_count: array
    dist_target: array
    dist_label: array                # index into task.disturbances
    labels: tuple[tuple[int, ...], ...]
    terminals: tuple[Terminal, ...]
    node_parent: array               # node 2c+flag -> parent node (NO_PARENT for starts, UNSEEN)
    node_label: array                # tick label or disturbance index of the discovering edge
    node_depth: array
    terminal_parent: array           # terminal t -> node whose tick first reached it
    terminal_label: array

    @property
    def size(self) -> int:
        return len(self.world)

    def ticks(self, c: int):
        first = self.tick_first[c]
        return zip(self.tick_target[first:first + self.tick_count[c]],
                   self.tick_label[first:first + self.tick_count[c]], strict=True)

    def disturbances(self, c: int):
        first = self.dist_first[c]
        return zip(self.dist_target[first:first + self.dist_count[c]],
                   self.dist_label[first:first + self.dist_count[c]], strict=True)


Entry = tuple[tuple[int, Status, int, int], ...]  # per outcome: (label, status, flip, memory id)


class _Explorer:
    """The breadth-first search itself; `explore` is its one entry point.

    The search loop is written for speed (it runs once per configuration of R, up to
    millions of times): the columns and dictionaries are local variables, and a new
    configuration is added inline."""

    def __init__(self, exe, task, with_disturbances: bool, max_configurations: int,
                 deadline: float | None = None, progress: Progress | None = None):
        self.deadline = deadline  # time.monotonic() at which the search gives up
        self.progress = progress  # told every PROGRESS_EVERY configurations
        self.next_report = PROGRESS_EVERY
        self.tick = exe.tick
        self.tick_reads = getattr(exe, "tick_reads", None)
        self.replay = _Replay()
        self.fresh = exe.initial_memory
        self.shift = len(task.atoms)
        self.limit = max_configurations
        self.disturbance_moves = tuple((d.pre_pos, d.pre_neg, d.add, d.delete)
                                       for d in task.disturbances) if with_disturbances else ()
        self.memory_ids: dict = {}
        self.memories: list = []
        self.key_to_config: dict[int, int] = {}
        self.world: list[int] = []
        self.memory_id = array("i")
        self.tick_first, self.tick_count = array("i"), array("i")
        self.dist_first, self.dist_count = array("i"), array("i")
        self.tick_target, self.tick_label = array("i"), array("i")
        self.dist_target, self.dist_label = array("i"), array("i")
        self.label_ids: dict[tuple[int, ...], int] = {(): 0}
        self.labels: list[tuple[int, ...]] = [()]
        # terminal (status, world) -> its id; the keys, in id order, are the terminals (each
        # stored as a Terminal record, looked up as the equal plain pair)
        self.terminal_ids: dict[tuple[Status, int], int] = {}
        self.terminal_parent, self.terminal_label = array("i"), array("i")
        self.node_parent, self.node_label = array("i"), array("i")
        self.node_depth = array("i")
        self.starts: list[int] = []
        # the tick memo: memory id -> {read mask: {world & mask: Entry}}, and the same
        # tables as a list, most recently used first
        self.memo: dict[int, dict[int, dict[int, Entry]]] = {}
        self.memo_order: dict[int, list[tuple[int, dict[int, Entry]]]] = {}

    def _limit_reached(self) -> LimitReached:
        return LimitReached(
            f"search limit reached: {self.limit} configurations explored without a "
            f"verdict (raise `max_configurations`, or verify from fewer start states)",
            "max_configurations")

    def intern(self, mem) -> int:
        mid = self.memory_ids.get(mem)
        if mid is None:
            mid = self.memory_ids[mem] = len(self.memories)
            self.memories.append(mem)
        return mid

    def add_config(self, key: int, w: int, mid: int) -> int:
        """Add configuration (w, memory mid), whose key is not known yet.

        Its tick columns are appended when it is expanded: configurations are created in
        the order their first node is queued, so (the queue being FIFO) they are expanded
        in creation order. Its disturbance columns start at -1 (not expanded), when the
        search has disturbances at all."""
        c = self.key_to_config[key] = len(self.world)
        if c >= self.limit:
            raise self._limit_reached()
        if not c & 0xFFF:
            if self.deadline is not None and time.monotonic() > self.deadline:
                raise LimitReached(f"limit reached: `timeout` ran out after {c:,} "
                                   "configurations explored, without a verdict", "timeout")
            if self.progress is not None and c >= self.next_report:
                self.next_report = c + PROGRESS_EVERY
                self.progress(Step(c, 0, f"{c:,} configurations explored"))
        self.world.append(w)
        self.memory_id.append(mid)
        if self.disturbance_moves:
            self.dist_first.append(-1)
            self.dist_count.append(-1)
        self.node_parent.extend(_UNSEEN_PAIR)
        self.node_label.extend(_NO_LABEL_PAIR)
        self.node_depth.extend(_NO_LABEL_PAIR)
        return c

    def label(self, choices: tuple[int, ...]) -> int:
        label = self.label_ids.get(choices)
        if label is None:
            label = self.label_ids[choices] = len(self.labels)
            self.labels.append(choices)
        return label

    def entry(self, choices: tuple[int, ...], status: int, w: int, w2: int, m2) -> tuple:
        """One outcome as the search stores it: (label, status, flip, memory id)."""
        return (self.label(choices) if choices else 0, _STATUS[status], w ^ w2,
                self.intern(m2) if status == RUNNING else -1)

    def ticked(self, w: int, mid: int) -> Entry:
        """Tick (w, memory mid) for every combination of choices; memoised (see above)."""
        mem = self.memories[mid]
        if self.tick_reads is None:
            return tuple(self.entry(choices, status, w, w2, m2) for choices, status, w2, m2
                         in tick_outcomes(self.tick, w, mem, self.replay))
        traced = self.tick_reads
        runs = _choice_runs(lambda choose: traced(w, mem, choose), self.replay)
        reads = 0
        for _, (_, _, _, r) in runs:
            reads |= r
        entry = tuple(self.entry(choices, status, w, w2, m2)
                      for choices, (status, w2, m2, _) in runs)
        tables = self.memo.setdefault(mid, {})
        table = tables.get(reads)
        if table is None:
            table = tables[reads] = {}
            self.memo_order.setdefault(mid, []).insert(0, (reads, table))
        table[w & reads] = entry
        return entry

    def add_starts(self, start_worlds: Iterable[int]) -> deque[int]:
        """The start configurations (world, fresh memory), in order, as the first
        configurations of the graph; returns the queue of their nodes (flag 0).

        The fresh memory is the first one interned (id 0), so the key of a start
        configuration is its world, and the distinct start worlds numbered in order of
        first appearance are the key table's first entries."""
        worlds = list(start_worlds)
        fresh = self.intern(self.fresh)
        ids = dict(zip(worlds, range(len(worlds)), strict=True))
        if len(ids) == len(worlds):
            starts = list(range(len(worlds)))
        else:  # a world repeats
            distinct = list(dict.fromkeys(worlds))
            ids = dict(zip(distinct, range(len(distinct)), strict=True))
            starts = [ids[w] for w in worlds]
        n = len(ids)
        if n > self.limit:
            raise self._limit_reached()
        self.key_to_config = ids if fresh == 0 else {fresh << self.shift | w: c
                                                      for w, c in ids.items()}
        self.world.extend(ids)
        self.memory_id.extend([fresh] * n)
        if self.disturbance_moves:
            self.dist_first.extend([-1] * n)
            self.dist_count.extend([-1] * n)
        self.node_parent.extend((NO_PARENT, UNSEEN) * n)
        self.node_label.extend(_NO_LABEL_PAIR * n)
        self.node_depth.extend((0, -1) * n)
        self.starts = starts
        if self.progress is not None and n >= PROGRESS_EVERY:
            self.progress(Step(n, 0, f"{n:,} start configurations"))
        return deque(range(0, 2 * n, 2))

    def run(self, start_worlds: Iterable[int]) -> None:
        """The search. Expanding the ticks of a configuration is inline (it happens once
        per configuration): look its tick up in the memo (or tick), then add each outcome's
        edge, and its target configuration or terminal if new."""
        queue = self.add_starts(start_worlds)
        node_parent, node_label, node_depth = self.node_parent, self.node_label, self.node_depth
        key_to_config, shift = self.key_to_config, self.shift
        world, memory_id = self.world, self.memory_id
        tick_first, tick_count = self.tick_first, self.tick_count
        dist_first, dist_count = self.dist_first, self.dist_count
        tick_target, tick_label = self.tick_target, self.tick_label
        moves, memo_order = self.disturbance_moves, self.memo_order
        terminal_ids = self.terminal_ids
        terminal_parent, terminal_label = self.terminal_parent, self.terminal_label
        add_config = self.add_config
        new_terminal = tuple.__new__  # what Terminal(status, world) does, without its frame
        while queue:
            node = queue.popleft()
            c = node >> 1
            depth = node_depth[node] + 1
            if c == len(tick_first):  # expand the ticks of c (once, from its first node)
                w, mid = world[c], memory_id[c]
                entry = None
                tables = memo_order.get(mid)
                if tables:
                    for k, (reads, table) in enumerate(tables):
                        entry = table.get(w & reads)
                        if entry is not None:
                            if k:
                                tables.insert(0, tables.pop(k))
                            break
                if entry is None:
                    entry = self.ticked(w, mid)
                tick_first.append(len(tick_target))
                tick_count.append(len(entry))
                for label, status, flip, mid2 in entry:
                    w2 = w ^ flip
                    tick_label.append(label)
                    if status != RUNNING:
                        end = (status, w2)
                        t = terminal_ids.get(end)
                        if t is None:  # a new terminal, first reached from this node
                            t = terminal_ids[new_terminal(Terminal, end)] = len(terminal_ids)
                            terminal_parent.append(node)
                            terminal_label.append(label)
                        tick_target.append(-1 - t)
                        continue
                    key = mid2 << shift | w2
                    c2 = key_to_config.get(key)
                    if c2 is None:
                        c2 = add_config(key, w2, mid2)
                    tick_target.append(c2)
                    reached = 2 * c2 + 1
                    if node_parent[reached] == UNSEEN:
                        node_parent[reached], node_label[reached] = node, label
                        node_depth[reached] = depth
                        queue.append(reached)
            if node & 1 and moves and dist_first[c] < 0:  # a disturbance may fire now
                self.expand_disturbances(node, c, depth, queue)
        for column in (dist_first, dist_count):
            if moves:  # never expanded (reached by disturbances only): no edges
                for c, value in enumerate(column):
                    if value < 0:
                        column[c] = 0
            else:
                column.frombytes(bytes(column.itemsize * len(world)))

    def expand_disturbances(self, node: int, c: int, depth: int, queue: deque[int]) -> None:
        """The disturbance edges of c, from its tick-reached node `node`."""
        dist_target, dist_label = self.dist_target, self.dist_label
        node_parent, key_to_config, shift = self.node_parent, self.key_to_config, self.shift
        self.dist_first[c] = len(dist_target)
        w, mid, n = self.world[c], self.memory_id[c], 0
        for index, (pre_pos, pre_neg, add, delete) in enumerate(self.disturbance_moves):
            if w & pre_pos == pre_pos and not w & pre_neg:
                w2 = (w & ~delete) | add
                key = mid << shift | w2
                c2 = key_to_config.get(key)
                if c2 is None:
                    c2 = self.add_config(key, w2, mid)
                dist_target.append(c2)
                dist_label.append(index)
                n += 1
                if node_parent[2 * c2] == UNSEEN:
                    node_parent[2 * c2], self.node_label[2 * c2] = node, index
                    self.node_depth[2 * c2] = depth
                    queue.append(2 * c2)
        self.dist_count[c] = n

    def terminal_records(self) -> tuple[Terminal, ...]:
        return cast("tuple[Terminal, ...]", tuple(self.terminal_ids))

    def graph(self) -> ConfigGraph:
        return ConfigGraph(self.world, self.memory_id, tuple(self.memories), tuple(self.starts),
                           self.tick_first, self.tick_count, self.tick_target, self.tick_label,
                           self.dist_first, self.dist_count, self.dist_target, self.dist_label,
                           tuple(self.labels), self.terminal_records(), self.node_parent,
                           self.node_label, self.node_depth, self.terminal_parent,
                           self.terminal_label)


RUNNING = int(Status.RUNNING)
_UNSEEN_PAIR = (UNSEEN, UNSEEN)
_NO_LABEL_PAIR = (-1, -1)


def explore(exe, task, start_worlds: Iterable[int], with_disturbances: bool,
            max_configurations: int, deadline: float | None = None,
            progress: Progress | None = None) -> ConfigGraph:
    """Breadth-first search of R from the start worlds (each with fresh memory).

    LimitReached as soon as more than `max_configurations` configurations are found, or
    when `deadline` (time.monotonic()) has passed. `progress` hears of every
    PROGRESS_EVERY configurations (the total is not known ahead: `Step.total` is 0)."""
    explorer = _Explorer(exe, task, with_disturbances, max_configurations, deadline, progress)
    explorer.run(start_worlds)
    return explorer.graph()
