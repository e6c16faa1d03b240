"""The closed-loop configuration graph of one tree in one world (DESIGN §6).

A configuration is (world state, tree memory). Its edges are ticks, one per combination of
outcomes of the actions that complete during the tick (found by re-running the tick with a
replaying `choose`, depth first over the choice points), and disturbances (between two ticks
at most one fires). The search is breadth first, so parent pointers give shortest runs.

To be exact about "at most one disturbance between two ticks", the search runs over *nodes*
(configuration, flag): flag 1 means "reached by a tick, a disturbance may fire now", flag 0
"reached by a disturbance or a start, the next event is a tick". Verdicts only ever look at
configurations; the flag only keeps impossible runs (two disturbances in a row) out of R.

Storage is compact: memories are interned (one id per distinct memory), a configuration is an
int key `memory_id << n_atoms | world` mapped to a dense id, and everything per
configuration or per edge lives in `array('i')` columns. Measured with tracemalloc on
blocksworld from all states (6 blocks: 8,565 configurations; 7 blocks: 90,278), the graph
keeps 140-190 bytes per configuration, with a peak of about 350 bytes per configuration
during the search (dictionary growth); the key dictionary and the world ints dominate.
"""

from __future__ import annotations

from array import array
from collections import deque
from dataclasses import dataclass
from typing import Callable, Iterable

from btsynth.bt.nodes import Status
from btsynth.errors import LimitReached

NO_PARENT = -1
UNSEEN = -2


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


def tick_outcomes(tick: Callable, world: int, memory, replay: _Replay | None = None
                  ) -> list[tuple[tuple[int, ...], Status, int, object]]:
    """Every (choices, status, world', memory') one tick from (world, memory) can produce.

    `replay` may be passed in to be reused across calls (it is reset here)."""
    replay = _Replay() if replay is None else replay
    replay.prefix = []
    choose = replay.choose
    results = []
    while True:
        replay.made = made = []
        replay.sizes = sizes = []
        status, new_world, new_memory = tick(world, memory, choose)
        if not made:
            results.append(((), status, new_world, new_memory))
            return results
        results.append((tuple(made), status, new_world, new_memory))
        j = len(made) - 1
        while j >= 0 and made[j] + 1 >= sizes[j]:
            j -= 1
        if j < 0:
            return results
        replay.prefix = made[:j] + [made[j] + 1]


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


@dataclass(frozen=True)
class Terminal:
    """Where a tick that ends the mission leads: root status and the final world."""

    status: Status
    world: int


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
                   self.tick_label[first:first + self.tick_count[c]])

    def disturbances(self, c: int):
        first = self.dist_first[c]
        return zip(self.dist_target[first:first + self.dist_count[c]],
                   self.dist_label[first:first + self.dist_count[c]])


class _Explorer:
    """The breadth-first search itself; `explore` is its one entry point."""

    def __init__(self, exe, task, with_disturbances: bool, max_configurations: int):
        self.tick = exe.tick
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
        self.terminal_ids: dict[tuple[int, int], int] = {}
        self.terminals: list[Terminal] = []
        self.terminal_parent, self.terminal_label = array("i"), array("i")
        self.node_parent, self.node_label = array("i"), array("i")
        self.node_depth = array("i")
        self.queue: deque[int] = deque()
        self.starts: list[int] = []

    def config(self, w: int, mem) -> int:
        mid = self.memory_ids.get(mem)
        if mid is None:
            mid = self.memory_ids[mem] = len(self.memories)
            self.memories.append(mem)
        key = mid << self.shift | w
        c = self.key_to_config.get(key)
        if c is None:
            c = self.new_config(key, w, mid)
        return c

    def new_config(self, key: int, w: int, mid: int) -> int:
        c = self.key_to_config[key] = len(self.world)
        if c >= self.limit:
            raise LimitReached(
                f"search limit reached: {self.limit} configurations explored without a "
                f"verdict (raise --max-configurations, or verify from fewer start states)")
        self.world.append(w)
        self.memory_id.append(mid)
        for column in (self.tick_first, self.tick_count, self.dist_first, self.dist_count):
            column.append(-1)
        self.node_parent.extend((UNSEEN, UNSEEN))
        self.node_label.extend((-1, -1))
        self.node_depth.extend((-1, -1))
        return c

    def discover(self, node: int, parent: int, label: int, depth: int) -> None:
        if self.node_parent[node] == UNSEEN:
            self.node_parent[node] = parent
            self.node_label[node] = label
            self.node_depth[node] = depth
            self.queue.append(node)

    def label(self, choices: tuple[int, ...]) -> int:
        label = self.label_ids.get(choices)
        if label is None:
            label = self.label_ids[choices] = len(self.labels)
            self.labels.append(choices)
        return label

    def terminal(self, status: Status, w: int, node: int, label: int) -> int:
        key = (int(status), w)
        t = self.terminal_ids.get(key)
        if t is None:
            t = self.terminal_ids[key] = len(self.terminals)
            self.terminals.append(Terminal(Status(status), w))
            self.terminal_parent.append(node)
            self.terminal_label.append(label)
        return t

    def expand_ticks(self, node: int, c: int, depth: int) -> None:
        tick_target, tick_label = self.tick_target, self.tick_label
        self.tick_first[c] = len(tick_target)
        outcomes = tick_outcomes(self.tick, self.world[c], self.memories[self.memory_id[c]],
                                 self.replay)
        self.tick_count[c] = len(outcomes)
        memory_ids, key_to_config, shift = self.memory_ids, self.key_to_config, self.shift
        node_parent = self.node_parent
        for choices, status, w2, m2 in outcomes:
            label = self.label(choices) if choices else 0
            if status == _RUNNING:
                mid = memory_ids.get(m2)
                if mid is None:
                    mid = memory_ids[m2] = len(self.memories)
                    self.memories.append(m2)
                key = mid << shift | w2
                c2 = key_to_config.get(key)
                if c2 is None:
                    c2 = self.new_config(key, w2, mid)
                tick_target.append(c2)
                if node_parent[2 * c2 + 1] == UNSEEN:
                    self.discover(2 * c2 + 1, node, label, depth)
            else:
                tick_target.append(-1 - self.terminal(status, w2, node, label))
            tick_label.append(label)

    def expand_disturbances(self, node: int, c: int, depth: int) -> None:
        self.dist_first[c] = len(self.dist_target)
        w, mid, n = self.world[c], self.memory_id[c], 0
        for index, (pre_pos, pre_neg, add, delete) in enumerate(self.disturbance_moves):
            if w & pre_pos == pre_pos and not w & pre_neg:
                w2 = (w & ~delete) | add
                c2 = self.key_to_config.get(mid << self.shift | w2)
                if c2 is None:
                    c2 = self.config(w2, self.memories[mid])
                self.dist_target.append(c2)
                self.dist_label.append(index)
                n += 1
                self.discover(2 * c2, node, index, depth)
        self.dist_count[c] = n

    def run(self, start_worlds: Iterable[int]) -> None:
        for w in start_worlds:
            c = self.config(w, self.fresh)
            self.starts.append(c)
            self.discover(2 * c, NO_PARENT, -1, 0)
        queue, tick_first, dist_first = self.queue, self.tick_first, self.dist_first
        node_depth, disturbing = self.node_depth, bool(self.disturbance_moves)
        while queue:
            node = queue.popleft()
            c = node >> 1
            depth = node_depth[node] + 1
            if tick_first[c] < 0:
                self.expand_ticks(node, c, depth)
            if node & 1 and disturbing and dist_first[c] < 0:
                self.expand_disturbances(node, c, depth)
        for column in (self.dist_first, self.dist_count):
            for c, value in enumerate(column):
                if value < 0:
                    column[c] = 0

    def graph(self) -> ConfigGraph:
        return ConfigGraph(self.world, self.memory_id, tuple(self.memories), tuple(self.starts),
                           self.tick_first, self.tick_count, self.tick_target, self.tick_label,
                           self.dist_first, self.dist_count, self.dist_target, self.dist_label,
                           tuple(self.labels), tuple(self.terminals), self.node_parent,
                           self.node_label, self.node_depth, self.terminal_parent,
                           self.terminal_label)


_RUNNING = Status.RUNNING


def explore(exe, task, start_worlds: Iterable[int], with_disturbances: bool,
            max_configurations: int) -> ConfigGraph:
    """Breadth-first search of R from the start worlds (each with fresh memory).

    LimitReached as soon as more than `max_configurations` configurations are found."""
    explorer = _Explorer(exe, task, with_disturbances, max_configurations)
    explorer.run(start_worlds)
    return explorer.graph()
