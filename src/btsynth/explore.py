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
blocksworld (6 blocks, `--from all`, about 80 k configurations), the graph costs roughly
200-250 bytes per configuration, most of it the key dictionary.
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


def tick_outcomes(tick: Callable, world: int, memory) -> list[tuple[tuple[int, ...], Status, int, object]]:
    """Every (choices, status, world', memory') one tick from (world, memory) can produce."""
    replay = _Replay()
    choose = replay.choose
    results = []
    while True:
        replay.made = made = []
        replay.sizes = sizes = []
        status, new_world, new_memory = tick(world, memory, choose)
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


def explore(exe, task, start_worlds: Iterable[int], with_disturbances: bool,
            max_configurations: int) -> ConfigGraph:
    """Breadth-first search of R from the start worlds (each with fresh memory)."""
    shift = len(task.atoms)
    tick = exe.tick
    disturbances = tuple((d.pre_pos, d.pre_neg, d.add, d.delete)
                         for d in task.disturbances) if with_disturbances else ()

    memory_ids: dict = {}
    memories: list = []
    key_to_config: dict[int, int] = {}
    world: list[int] = []
    memory_id = array("i")
    tick_first, tick_count = array("i"), array("i")
    dist_first, dist_count = array("i"), array("i")
    tick_target, tick_label = array("i"), array("i")
    dist_target, dist_label = array("i"), array("i")
    label_ids: dict[tuple[int, ...], int] = {}
    labels: list[tuple[int, ...]] = []
    terminal_ids: dict[tuple[int, int], int] = {}
    terminals: list[Terminal] = []
    terminal_parent, terminal_label = array("i"), array("i")
    node_parent, node_label, node_depth = array("i"), array("i"), array("i")
    queue: deque[int] = deque()

    def config(w: int, mem) -> int:
        mid = memory_ids.get(mem)
        if mid is None:
            mid = memory_ids[mem] = len(memories)
            memories.append(mem)
        key = mid << shift | w
        c = key_to_config.get(key)
        if c is None:
            c = key_to_config[key] = len(world)
            if c >= max_configurations:
                raise LimitReached(
                    f"search limit reached: {max_configurations} configurations explored "
                    f"without a verdict (raise --max-configurations, or verify --from init)")
            world.append(w)
            memory_id.append(mid)
            for column in (tick_first, tick_count, dist_first, dist_count):
                column.append(-1)
            node_parent.extend((UNSEEN, UNSEEN))
            node_label.extend((-1, -1))
            node_depth.extend((-1, -1))
        return c

    def discover(node: int, parent: int, label: int, depth: int) -> None:
        if node_parent[node] == UNSEEN:
            node_parent[node] = parent
            node_label[node] = label
            node_depth[node] = depth
            queue.append(node)

    fresh = exe.initial_memory
    starts = []
    for w in start_worlds:
        c = config(w, fresh)
        starts.append(c)
        discover(2 * c, NO_PARENT, -1, 0)

    running = Status.RUNNING
    while queue:
        node = queue.popleft()
        c = node >> 1
        depth = node_depth[node] + 1
        w = world[c]
        if tick_first[c] < 0:
            mem = memories[memory_id[c]]
            tick_first[c] = len(tick_target)
            outcomes = tick_outcomes(tick, w, mem)
            tick_count[c] = len(outcomes)
            for choices, status, w2, m2 in outcomes:
                label = label_ids.get(choices)
                if label is None:
                    label = label_ids[choices] = len(labels)
                    labels.append(choices)
                if status == running:
                    c2 = config(w2, m2)
                    tick_target.append(c2)
                    discover(2 * c2 + 1, node, label, depth)
                else:
                    tkey = (int(status), w2)
                    t = terminal_ids.get(tkey)
                    if t is None:
                        t = terminal_ids[tkey] = len(terminals)
                        terminals.append(Terminal(Status(status), w2))
                        terminal_parent.append(node)
                        terminal_label.append(label)
                    tick_target.append(-1 - t)
                tick_label.append(label)
        if node & 1 and disturbances and dist_first[c] < 0:
            dist_first[c] = len(dist_target)
            n = 0
            mid = memory_id[c]
            for index, (pre_pos, pre_neg, add, delete) in enumerate(disturbances):
                if w & pre_pos == pre_pos and not w & pre_neg:
                    w2 = (w & ~delete) | add
                    key = mid << shift | w2
                    c2 = key_to_config.get(key)
                    if c2 is None:
                        c2 = config(w2, memories[mid])
                    dist_target.append(c2)
                    dist_label.append(index)
                    n += 1
                    discover(2 * c2, node, index, depth)
            dist_count[c] = n
    for column in (dist_first, dist_count):
        for c in range(len(world)):
            if column[c] < 0:
                column[c] = 0
    return ConfigGraph(world, memory_id, tuple(memories), tuple(starts), tick_first, tick_count,
                       tick_target, tick_label, dist_first, dist_count, dist_target, dist_label,
                       tuple(labels), tuple(terminals), node_parent, node_label, node_depth,
                       terminal_parent, terminal_label)
