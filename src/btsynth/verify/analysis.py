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

from array import array
from dataclasses import dataclass
from itertools import accumulate

from btsynth.bt.nodes import Status
from btsynth.common import ViolationKind
from btsynth.task.ground import GroundTask
from btsynth.task.statespace import Recoverability
from btsynth.verify.explore import UNSEEN, ConfigGraph

DEAD_END, FALSE_SUCCESS, LIVELOCK = (ViolationKind.DEAD_END, ViolationKind.FALSE_SUCCESS,
                                     ViolationKind.LIVELOCK)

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

    recoverable: dict[int, bool]  # world -> recoverable, for the worlds asked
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
    where the root fails, and where the nominal continuation misses goal-SUCCESS (a
    configuration whose nominal run reaches the goal is in a recoverable world)."""
    known = dict(rec.of({t.world for t in graph.terminals if t.status == Status.FAILURE}))
    kinds = _classify_terminals(task, graph, known)
    goal_terminals = frozenset(t for t, term in enumerate(graph.terminals)
                               if term.status == Status.SUCCESS and kinds[t] is None)
    sources = _terminal_sources(graph, kinds)
    nominal_edge = _nominal_edges(graph)
    to_goal, nominal_end = _nominal_runs(graph, nominal_edge, goal_terminals)
    worlds = graph.world
    missed = [c for c in range(graph.size) if to_goal[c] == NEVER]
    known.update(rec.of({worlds[c] for c in missed + list(sources[DEAD_END])}
                        - known.keys()))
    stuck = tuple(c for c in missed if known[worlds[c]])
    livelocked = tuple(c for c in stuck if not _ends_in_violation(nominal_end[c], kinds))
    bad = set(sources[DEAD_END]) | set(sources[FALSE_SUCCESS]) | set(stuck)
    region = _region(graph, bad, to_goal)
    converges = not (livelocked or sources[DEAD_END] or sources[FALSE_SUCCESS])
    worst = max((d for d in to_goal if d != NEVER), default=None) if converges else None
    uncovered = _uncovered(graph, kinds, sources, known, stuck, livelocked)
    return Analysis(known, tuple(kinds), goal_terminals, sources, tuple(nominal_edge),
                    tuple(to_goal), livelocked, stuck, frozenset(region), worst, uncovered)


def _classify_terminals(task: GroundTask, graph: ConfigGraph,
                        known: dict[int, bool]) -> list[str | None]:
    """DEAD_END, FALSE_SUCCESS or None per terminal; `known` holds the recoverability of
    every world where the root returns FAILURE."""
    kinds: list[str | None] = []
    success, goal_holds = Status.SUCCESS, task.goal_holds
    for status, world in graph.terminals:
        if status == success:
            kinds.append(None if goal_holds(world) else FALSE_SUCCESS)
        else:
            kinds.append(DEAD_END if known[world] else None)
    return kinds


def _terminal_sources(graph: ConfigGraph, kinds: list[str | None]
                      ) -> dict[str, tuple[int, ...]]:
    found: dict[str, list[int]] = {DEAD_END: [], FALSE_SUCCESS: []}
    target, first, count = (graph.tick_target.tolist(), graph.tick_first.tolist(),
                            graph.tick_count.tolist())
    for c in range(graph.size):
        f = first[c]
        for t in target[f:f + count[c]]:
            if t < 0 and kinds[-1 - t] is not None:
                found[kinds[-1 - t]].append(c)
    return {kind: tuple(dict.fromkeys(cs)) for kind, cs in found.items()}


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


def _ends_in_violation(end: int, kinds: list[str | None]) -> bool:
    return end < 0 and kinds[-1 - end] is not None


def _reverse(n: int, first: array, count: array, target: array) -> tuple[list, list]:
    """Predecessor lists in CSR form for the configuration-to-configuration edges: the
    predecessors of c are preds[offsets[c]:offsets[c + 1]]. (Plain lists: element access
    is cheaper than on the graph's compact arrays.)"""
    first_l, count_l, target_l = first.tolist(), count.tolist(), target.tolist()
    degree = [0] * (n + 1)
    for t in target_l:
        if t >= 0:
            degree[t + 1] += 1
    offsets = list(accumulate(degree))
    fill = offsets[:]
    preds = [0] * offsets[n]
    for c in range(n):
        f = first_l[c]
        for t in target_l[f:f + count_l[c]]:
            if t >= 0:
                preds[fill[t]] = c
                fill[t] += 1
    return offsets, preds


def _region(graph: ConfigGraph, bad: set[int], to_goal: list[int]) -> set[int]:
    """Start worlds whose start configuration reaches goal-SUCCESS nominally and from which
    no run (ticks with any outcome, at most one disturbance between two ticks) reaches a
    bad configuration."""
    worlds = graph.world
    if bad:
        marked = (_bad_by_node if graph.dist_target else _bad_by_config)(graph, bad)
        bad_start_worlds = {worlds[c] for c in graph.starts if marked[c]}
    else:
        bad_start_worlds = set()
    return {worlds[c] for c in graph.starts
            if to_goal[c] != NEVER and worlds[c] not in bad_start_worlds}


def _bad_by_config(graph: ConfigGraph, bad: set[int]) -> bytearray:
    """c -> a bad configuration is reachable from c by ticks; exact without disturbances,
    where both nodes of a configuration have the same (tick) edges."""
    n = graph.size
    offsets, preds = _reverse(n, graph.tick_first, graph.tick_count, graph.tick_target)
    marked = bytearray(n)
    stack = list(bad)
    for c in stack:
        marked[c] = 1
    while stack:  # any order: only the marked set matters
        c = stack.pop()
        for p in preds[offsets[c]:offsets[c + 1]]:
            if not marked[p]:
                marked[p] = 1
                stack.append(p)
    return marked


def _bad_by_node(graph: ConfigGraph, bad: set[int]) -> bytearray:
    """c -> a bad configuration is reachable from node (c, flag 0), searching the nodes
    backwards: a tick-reached node from either node of its tick predecessors, a
    disturbance-reached node from the tick-reached node of its predecessor."""
    n = graph.size
    offsets, preds = _reverse(n, graph.tick_first, graph.tick_count, graph.tick_target)
    dist_offsets, dist_preds = _reverse(n, graph.dist_first, graph.dist_count,
                                        graph.dist_target)
    seen = graph.node_parent.tolist()
    marked = bytearray(2 * n)  # node 2c + flag -> a bad configuration is reachable from it
    stack = []
    for c in bad:
        for node in (2 * c, 2 * c + 1):
            if seen[node] != UNSEEN:
                marked[node] = 1
                stack.append(node)
    while stack:  # any order: only the marked set matters
        node = stack.pop()
        c = node >> 1
        if node & 1:  # reached by a tick: from either node of a tick predecessor
            for p in preds[offsets[c]:offsets[c + 1]]:
                for q in (2 * p, 2 * p + 1):
                    if not marked[q] and seen[q] != UNSEEN:
                        marked[q] = 1
                        stack.append(q)
        else:  # reached by a disturbance: from the tick-reached node of its predecessor
            for p in dist_preds[dist_offsets[c]:dist_offsets[c + 1]]:
                q = 2 * p + 1
                if not marked[q] and seen[q] != UNSEEN:
                    marked[q] = 1
                    stack.append(q)
    return marked[0::2]


def _uncovered(graph: ConfigGraph, kinds: list[str | None], sources: dict,
               known: dict[int, bool], stuck: tuple[int, ...],
               livelocked: tuple[int, ...]) -> Uncovered:
    worlds = graph.world
    terminal_worlds: dict[str, set[int]] = {DEAD_END: set(), FALSE_SUCCESS: set()}
    for t, kind in enumerate(kinds):
        if kind is not None:
            terminal_worlds[kind].add(graph.terminals[t].world)
    unrecoverable = {w for w, recoverable in known.items() if not recoverable}
    return Uncovered(
        dead_ends=tuple(sorted(terminal_worlds[DEAD_END])),
        dead_end_sources=tuple(sorted({worlds[c] for c in sources[DEAD_END]
                                       if known[worlds[c]]})),
        livelocks=tuple(sorted({worlds[c] for c in livelocked})),
        false_successes=tuple(sorted(terminal_worlds[FALSE_SUCCESS])),
        unrecoverable=tuple(sorted(unrecoverable)),
        stuck_configurations=len(stuck))
