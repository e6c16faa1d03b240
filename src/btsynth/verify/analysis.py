"""The one analysis of the closed loop: what the tick and disturbance edges of R say about
convergence (docs/design.md §6).

Every consumer reads this: the verdict and its figures (`verifier.py`), the region of
attraction, `compare` and `check` (through `verify`), and robust synthesis (the uncovered
world states by kind, `Uncovered`).

- a tick in R whose root status is FAILURE in a recoverable world state is a **dead end**;
- a tick in R whose root status is SUCCESS while the goal is false is a **false success**;
- a configuration of R with a recoverable world whose **nominal continuation** (every action
  that completes takes its success outcome, outcome 0; no disturbance fires) never reaches
  goal-SUCCESS is a **livelock**, whatever failure or disturbance might have let the tree out
  of its loop. The nominal continuation is deterministic: it follows, from each
  configuration, the one tick edge whose choices are all 0. It either reaches goal-SUCCESS,
  ends in another terminal, or cycles. A configuration whose nominal continuation ends in a
  dead end or a false success is counted with that violation, not as a livelock.

Fairness lets failures and disturbances happen only finitely often, so a run with none of
them is fair: progress must never depend on one. Hence `worst_case_ticks`, the longest
nominal continuation from any configuration of R to goal-SUCCESS, is finite whenever the tree
converges: it counts the ticks to the goal after the last failure or disturbance.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from itertools import chain, compress, repeat

from btsynth.bt.nodes import Status
from btsynth.common import ViolationKind
from btsynth.task.ground import GroundTask
from btsynth.task.statespace import Recoverability
from btsynth.verify.explore import UNSEEN, ConfigGraph

DEAD_END, FALSE_SUCCESS, LIVELOCK = (ViolationKind.DEAD_END, ViolationKind.FALSE_SUCCESS,
                                     ViolationKind.LIVELOCK)

SUCCESS, FAILURE = Status.SUCCESS, Status.FAILURE
NEVER = -1  # to_goal of a configuration whose nominal continuation misses goal-SUCCESS


@dataclass(frozen=True)
class Uncovered:
    """The world states (sorted bitsets) from which a tree does not converge, by kind."""

    dead_ends: tuple[int, ...] = ()  # recoverable worlds in which the root returns FAILURE
    dead_end_sources: tuple[int, ...] = ()  # recoverable worlds the failing ticks start from
    livelocks: tuple[int, ...] = ()  # recoverable worlds of livelocked configurations
    false_successes: tuple[int, ...] = ()  # worlds in which the root returns SUCCESS, goal false
    unrecoverable: tuple[int, ...] = ()  # worlds met where the goal is out of reach
    stuck_configurations: int = 0  # recoverable configurations that do not converge


@dataclass(frozen=True)
class Analysis:
    """What the edges of R say, per configuration and per terminal."""

    terminal_kinds: tuple[str | None, ...]  # per terminal: DEAD_END, FALSE_SUCCESS or None
    goal_terminals: frozenset[int]  # terminals where the root returns SUCCESS, goal holding
    sources: dict[str, tuple[int, ...]]  # DEAD_END / FALSE_SUCCESS -> configurations ticking
    #                                      into such a terminal
    nominal_edge: tuple[int, ...]  # c -> index (into graph.tick_target) of its nominal tick
    to_goal: tuple[int, ...]  # c -> ticks of its nominal continuation to goal-SUCCESS, or NEVER
    livelocked: tuple[int, ...]  # livelock configurations, in id order
    stuck: tuple[int, ...]  # recoverable configurations whose nominal run misses the goal
    region: frozenset[int]  # start worlds from which the tree converges
    worst_case_ticks: int | None  # max to_goal over R; None unless the tree converges
    uncovered: Uncovered

    @property
    def converges(self) -> bool:
        return not (self.livelocked or self.sources[DEAD_END] or self.sources[FALSE_SUCCESS])

    def nominal_target(self, graph: ConfigGraph, c: int) -> int:
        """Where the nominal tick of c leads (a configuration >= 0, or terminal -1 - t)."""
        return graph.tick_target[self.nominal_edge[c]]


def analyse(task: GroundTask, graph: ConfigGraph, rec: Recoverability) -> Analysis:
    """The analysis of R. Recoverability is only asked of the world states where it matters:
    where the root fails, where the nominal continuation misses goal-SUCCESS (a
    configuration whose nominal run reaches the goal is in a recoverable world), and where
    a tick into a dead end starts.

    Like the search, it visits every configuration of R: world states are big integers, and
    set and dictionary operations on them are what costs, so each world is looked up where
    it is needed rather than gathered into sets first."""
    recoverable = rec.recoverable
    kinds, goal_terminals = _classify_terminals(task, graph, recoverable)
    sources = _terminal_sources(graph, kinds)
    nominal_edge = _nominal_edges(graph)
    to_goal, nominal_end = _nominal_runs(graph, nominal_edge, goal_terminals)
    worlds = graph.world
    stuck_list: list[int] = []
    unrecoverable: set[int] = set()  # of the worlds asked, those the goal is out of reach from
    for c, d in enumerate(to_goal):
        if d == NEVER:
            w = worlds[c]
            if recoverable(w):
                stuck_list.append(c)
            else:
                unrecoverable.add(w)
    stuck = tuple(stuck_list)
    violating_ends = {-1 - t for t, kind in enumerate(kinds) if kind is not None}
    livelocked = tuple(c for c in stuck if nominal_end[c] not in violating_ends)
    bad = set(sources[DEAD_END])
    bad.update(sources[FALSE_SUCCESS])
    bad.update(stuck)
    region = _region(graph, bad, to_goal)
    converges = not (livelocked or sources[DEAD_END] or sources[FALSE_SUCCESS])
    worst = max((d for d in to_goal if d != NEVER), default=None) if converges else None
    uncovered = _uncovered(graph, kinds, sources, to_goal, recoverable, unrecoverable, stuck,
                           livelocked)
    return Analysis(tuple(kinds), goal_terminals, sources, tuple(nominal_edge),
                    tuple(to_goal), livelocked, stuck, frozenset(region), worst, uncovered)


def _classify_terminals(task: GroundTask, graph: ConfigGraph,
                        recoverable: Callable[[int], bool]
                        ) -> tuple[list[str | None], frozenset[int]]:
    """(DEAD_END, FALSE_SUCCESS or None per terminal, the goal-SUCCESS terminals)."""
    kinds: list[str | None] = []
    goal: list[int] = []
    goal_holds = task.goal_holds
    for t, (status, world) in enumerate(graph.terminals):
        if status == SUCCESS:
            if goal_holds(world):
                goal.append(t)
                kinds.append(None)
            else:
                kinds.append(FALSE_SUCCESS)
        else:
            kinds.append(DEAD_END if recoverable(world) else None)
    return kinds, frozenset(goal)


def _edge_sources(graph: ConfigGraph) -> Sequence[int]:
    """Per tick edge, the configuration it leaves (edges are stored by configuration)."""
    count = graph.tick_count
    if count.count(1) == len(count):  # one tick each (no choice point): edge c leaves c
        return range(len(count))
    return list(chain.from_iterable(map(repeat, range(len(count)), count)))


def _terminal_sources(graph: ConfigGraph, kinds: list[str | None]
                      ) -> dict[str, tuple[int, ...]]:
    """DEAD_END / FALSE_SUCCESS -> the configurations ticking into such a terminal, in id
    order. (Each kind is one pass over the tick edges, filtered at C speed.)"""
    found: dict[str, tuple[int, ...]] = {DEAD_END: (), FALSE_SUCCESS: ()}
    target = graph.tick_target
    for kind in found:
        targets = {-1 - t for t, k in enumerate(kinds) if k == kind}  # as tick targets
        if targets:
            ticking = compress(_edge_sources(graph), map(targets.__contains__, target))
            found[kind] = tuple(dict.fromkeys(ticking))
    return found


def _nominal_edges(graph: ConfigGraph) -> list[int]:
    """Per configuration, the index of its tick edge whose choices are all 0 (success).

    The search enumerates a tick's outcomes all-zero first (`explore.py`), so that is the
    first edge of every configuration; checked, with a scan as the fallback."""
    nominal_label = [not any(choices) for choices in graph.labels]
    first, tick_label = graph.tick_first.tolist(), graph.tick_label
    if all(nominal_label[tick_label[f]] for f in first):
        return first
    count = graph.tick_count.tolist()
    edges = []
    for c in range(graph.size):
        f = first[c]
        for e in range(f, f + count[c]):
            if nominal_label[tick_label[e]]:
                edges.append(e)
                break
        else:
            raise AssertionError(f"configuration {c} has no nominal tick")
    return edges


_ON_PATH = -3  # to_goal of a configuration on the nominal run being followed


def _nominal_runs(graph: ConfigGraph, nominal_edge: list[int],
                  goal_terminals: frozenset[int]) -> tuple[list[int], list[int]]:
    """(to_goal, end) per configuration: the ticks its nominal continuation takes to
    goal-SUCCESS (NEVER if it does not), and the terminal it ends in (-1 - t), or
    `graph.size` when it cycles. Each configuration is followed once: a run stops at the
    first configuration already decided, or on its own path (a cycle)."""
    n = graph.size
    target = graph.tick_target.tolist()
    nominal = [target[e] for e in nominal_edge]
    is_goal = [t in goal_terminals for t in range(len(graph.terminals))]
    to_goal = [UNSEEN] * n
    end = [0] * n
    for c in range(n):
        if to_goal[c] != UNSEEN:
            continue
        path = []
        current = c
        while True:
            to_goal[current] = _ON_PATH
            path.append(current)
            nxt = nominal[current]
            if nxt < 0:
                value, last = (1 if is_goal[-1 - nxt] else NEVER), nxt
                break
            known = to_goal[nxt]
            if known == UNSEEN:
                current = nxt
                continue
            if known == _ON_PATH:
                value, last = NEVER, n
            else:
                value, last = (NEVER if known == NEVER else known + 1), end[nxt]
            break
        for p in reversed(path):
            to_goal[p], end[p] = value, last
            if value != NEVER:
                value += 1
    return to_goal, end


def _region(graph: ConfigGraph, bad: set[int], to_goal: list[int]) -> set[int]:
    """Start worlds whose start configuration reaches goal-SUCCESS nominally and from which
    no run (ticks with any outcome, at most one disturbance between two ticks) reaches a
    bad configuration.

    Only the part of R those start configurations reach is searched: forwards from them
    (with a single start, as from init, the first bad configuration met decides), then, if
    bad configurations were met, backwards from those within the part reached. Without
    disturbances both nodes of a configuration have the same (tick) edges, and its
    tick-reached node stands for both."""
    worlds = graph.world
    candidates = [c for c in dict.fromkeys(graph.starts) if to_goal[c] != NEVER]
    if not bad or not candidates:
        return {worlds[c] for c in candidates}
    successors = _node_successors(graph)
    flag = 0 if graph.dist_target else 1
    seeds = [2 * c + flag for c in candidates]
    reached, meets_bad = _reached(seeds, successors, bad)
    if not meets_bad:
        return {worlds[c] for c in candidates}
    if len(seeds) == 1:
        return set()
    marked = _reaching_bad(reached, successors, bad)
    return {worlds[c] for c, seed in zip(candidates, seeds, strict=True) if seed not in marked}


def _node_successors(graph: ConfigGraph) -> Callable[[int], list[int]]:
    """node 2c + flag -> its successor nodes: a tick of c reaches (t, 1) for each
    configuration t it leads to; a tick-reached node (c, 1) is also followed by the
    disturbances of c, each reaching (t, 0). (Plain lists: cheaper to index than the
    graph's compact arrays.)"""
    first, count = graph.tick_first.tolist(), graph.tick_count.tolist()
    target = graph.tick_target.tolist()
    d_first, d_count = graph.dist_first.tolist(), graph.dist_count.tolist()
    d_target = graph.dist_target.tolist()

    def successors(node: int) -> list[int]:
        c = node >> 1
        f = first[c]
        found = [2 * t + 1 for t in target[f:f + count[c]] if t >= 0]
        if node & 1 and d_target:
            f = d_first[c]
            found.extend(2 * t for t in d_target[f:f + d_count[c]])
        return found
    return successors


def _reached(seeds: list[int], successors: Callable[[int], list[int]], bad: set[int]
             ) -> tuple[list[int], bool]:
    """(the nodes reachable from the distinct `seeds`, seeds first; whether a node of a bad
    configuration is among them). With a single seed the search ends at the first bad
    node: that answers for the seed."""
    order, seen = list(seeds), set(seeds)
    meets_bad = any(node >> 1 in bad for node in order)
    if meets_bad and len(seeds) == 1:
        return order, True
    for node in order:  # grows while it is walked
        for nxt in successors(node):
            if nxt not in seen:
                seen.add(nxt)
                order.append(nxt)
                if nxt >> 1 in bad:
                    if len(seeds) == 1:
                        return order, True
                    meets_bad = True
    return order, meets_bad


def _reaching_bad(reached: list[int], successors: Callable[[int], list[int]],
                  bad: set[int]) -> set[int]:
    """The nodes of `reached` (closed under `successors`) from which a node of a bad
    configuration is reachable: backwards from the bad ones, over the edges among them."""
    preds: dict[int, list[int]] = {}
    for node in reached:
        for nxt in successors(node):
            preds.setdefault(nxt, []).append(node)
    stack = [node for node in reached if node >> 1 in bad]
    marked = set(stack)
    while stack:  # any order: only the marked set matters
        for p in preds.get(stack.pop(), ()):
            if p not in marked:
                marked.add(p)
                stack.append(p)
    return marked


def _uncovered(graph: ConfigGraph, kinds: list[str | None], sources: dict,
               to_goal: list[int], recoverable: Callable[[int], bool],
               missed_unrecoverable: set[int], stuck: tuple[int, ...],
               livelocked: tuple[int, ...]) -> Uncovered:
    """The world states by kind; `missed_unrecoverable` are the unrecoverable worlds of the
    configurations whose nominal run misses the goal (every other world of those is
    recoverable). Terminals are distinct (status, world) pairs, so the worlds of the
    terminals of one kind are distinct already."""
    worlds = graph.world
    unrecoverable = set(missed_unrecoverable)
    terminal_worlds: dict[str, list[int]] = {DEAD_END: [], FALSE_SUCCESS: []}
    for (status, world), kind in zip(graph.terminals, kinds, strict=True):
        if kind is not None:
            terminal_worlds[kind].append(world)
        elif status == FAILURE:
            unrecoverable.add(world)
    recoverable_sources = set()
    for c in sources[DEAD_END]:
        w = worlds[c]
        if to_goal[c] == NEVER:
            if w not in missed_unrecoverable:
                recoverable_sources.add(w)
        elif recoverable(w):
            recoverable_sources.add(w)
        else:
            unrecoverable.add(w)
    return Uncovered(
        dead_ends=tuple(sorted(terminal_worlds[DEAD_END])),
        dead_end_sources=tuple(sorted(recoverable_sources)),
        livelocks=tuple(sorted({worlds[c] for c in livelocked})),
        false_successes=tuple(sorted(terminal_worlds[FALSE_SUCCESS])),
        unrecoverable=tuple(sorted(unrecoverable)),
        stuck_configurations=len(stuck))
