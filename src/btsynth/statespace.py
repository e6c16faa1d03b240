"""The ground state graph of a task: which world states exist and which are recoverable.

The verifier needs two facts about world states that do not depend on any tree: the states
the closed loop can ever see (`reachable_states`, the start set of `--from all`), and the
states from which the goal can still be reached with the domain's skills (`recoverable`,
DESIGN §6). Both are plain breadth-first searches over integer bitsets.
"""

from __future__ import annotations

from collections import deque
from typing import Iterable

from btsynth.ground import GroundTask


def _moves(task: GroundTask, failures: str, disturbances: bool) -> tuple[tuple[int, int, int, int], ...]:
    """Every world change as (pre_pos, pre_neg, add, delete)."""
    moves = [(s.pre_pos, s.pre_neg, s.add, s.delete) for s in task.skills]
    if failures != "none":
        moves += [(s.pre_pos, s.pre_neg, f.add, f.delete)
                  for s in task.skills for f in s.failures]
    if disturbances:
        moves += [(d.pre_pos, d.pre_neg, d.add, d.delete) for d in task.disturbances]
    return tuple(sorted(set(moves)))


def _successors(moves, state: int) -> list[int]:
    return [(state & ~delete) | add for pre_pos, pre_neg, add, delete in moves
            if state & pre_pos == pre_pos and not state & pre_neg]


def closure(task: GroundTask, seeds: Iterable[int], failures: str = "none",
            disturbances: bool = False) -> dict[int, list[int]]:
    """All states reachable from `seeds`, each with its successor list (in discovery order)."""
    moves = _moves(task, failures, disturbances)
    graph: dict[int, list[int]] = {}
    queue = deque()
    for seed in seeds:
        if seed not in graph:
            graph[seed] = []
            queue.append(seed)
    while queue:
        state = queue.popleft()
        successors = _successors(moves, state)
        graph[state] = successors
        for nxt in successors:
            if nxt not in graph:
                graph[nxt] = []
                queue.append(nxt)
    return graph


def reachable_states(task: GroundTask, failures: str = "none",
                     disturbances: bool = False) -> tuple[int, ...]:
    """The world states reachable from the initial state, sorted (start set of `--from all`)."""
    return tuple(sorted(closure(task, (task.initial,), failures, disturbances)))


def recoverable(task: GroundTask, states: Iterable[int]) -> frozenset[int]:
    """Those of `states` (and of their successors) from which the skills can reach the goal."""
    graph = closure(task, states)
    predecessors: dict[int, list[int]] = {s: [] for s in graph}
    for state, successors in graph.items():
        for nxt in successors:
            predecessors[nxt].append(state)
    good = {s for s in graph if task.goal_holds(s)}
    queue = deque(good)
    while queue:
        state = queue.popleft()
        for prev in predecessors[state]:
            if prev not in good:
                good.add(prev)
                queue.append(prev)
    return frozenset(good)
