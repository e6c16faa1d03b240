"""The ground state graph of a task: which world states exist and which are recoverable.

The verifier needs two facts about world states that do not depend on any tree: the states
the closed loop can ever see (the start set of `--from all`: reachable from the initial
state by skill successes, declared failure outcomes and disturbances, as the regime allows),
and the states from which the goal can still be reached with the domain's skills
(recoverable, DESIGN §6). One breadth-first search over integer bitsets gives both.
"""

from __future__ import annotations

import heapq
from collections import deque
from dataclasses import dataclass
from typing import Iterable

from btsynth.ground import GroundTask

Move = tuple[int, int, int, int]  # (pre_pos, pre_neg, add, delete)


def skill_moves(task: GroundTask) -> tuple[Move, ...]:
    return tuple(sorted({(s.pre_pos, s.pre_neg, s.add, s.delete) for s in task.skills}))


def other_moves(task: GroundTask, failures: str, disturbances: bool) -> tuple[Move, ...]:
    """World changes besides skill successes: failure outcomes, disturbances."""
    moves = set()
    if failures != "none":
        moves |= {(s.pre_pos, s.pre_neg, f.add, f.delete) for s in task.skills
                  for f in s.failures}
    if disturbances:
        moves |= {(d.pre_pos, d.pre_neg, d.add, d.delete) for d in task.disturbances}
    return tuple(sorted(moves))


class Successors:
    """The states one move away from a state (plain scan: measured as fast as bucketing
    moves by precondition atoms on blocksworld, and simpler)."""

    def __init__(self, moves: Iterable[Move]) -> None:
        self.moves = tuple(moves)

    def __bool__(self) -> bool:
        return bool(self.moves)

    def __call__(self, state: int) -> list[int]:
        return [(state & ~delete) | add for pre_pos, pre_neg, add, delete in self.moves
                if state & pre_pos == pre_pos and not state & pre_neg]


@dataclass(frozen=True)
class StateSpace:
    states: tuple[int, ...]  # sorted: every state reachable from the seeds
    recoverable: frozenset[int]  # those from which skill successes can reach the goal

    def is_recoverable(self, state: int) -> bool:
        return state in self.recoverable


def state_space(task: GroundTask, failures: str = "none", disturbances: bool = False,
                seeds: Iterable[int] | None = None) -> StateSpace:
    """States reachable from `seeds` (default: the initial state) and which are recoverable."""
    by_skill = Successors(skill_moves(task))
    by_other = Successors(other_moves(task, failures, disturbances))
    start = (task.initial,) if seeds is None else tuple(seeds)
    skill_preds: dict[int, list[int]] = {s: [] for s in start}
    queue = deque(skill_preds)
    has_other = bool(by_other)
    while queue:
        state = queue.popleft()
        for nxt in by_skill(state):
            preds = skill_preds.get(nxt)
            if preds is None:
                skill_preds[nxt] = preds = []
                queue.append(nxt)
            preds.append(state)
        for nxt in by_other(state) if has_other else ():
            if nxt not in skill_preds:
                skill_preds[nxt] = []
                queue.append(nxt)
    good = {s for s in skill_preds if task.goal_holds(s)}
    queue = deque(good)
    while queue:
        for prev in skill_preds[queue.popleft()]:
            if prev not in good:
                good.add(prev)
                queue.append(prev)
    return StateSpace(tuple(sorted(skill_preds)), frozenset(good))


def reachable_states(task: GroundTask, failures: str = "none",
                     disturbances: bool = False) -> tuple[int, ...]:
    """The world states reachable from the initial state, sorted (start set of `--from all`)."""
    return state_space(task, failures, disturbances).states


def recoverable(task: GroundTask, states: Iterable[int]) -> frozenset[int]:
    """Those of `states` (and of their successors) from which the skills can reach the goal."""
    return state_space(task, "none", False, states).recoverable


class Recoverability:
    """Is the goal reachable from a state with the domain's skills? Memoised per state.

    With a `space` (the whole reachable state space, as `--from all` computes anyway) a state
    of that space is looked up; any other state is decided by a best-first search towards
    the goal (fewest unsatisfied goal literals first). A search that finds the goal, or a
    state already known to be recoverable, marks its path recoverable; a search that runs out
    of states has explored a set closed under the skills without a goal state, so every state
    it saw is unrecoverable. Exact either way, and cheap from `--from init` on large domains,
    where enumerating the whole state space would not be.
    """

    def __init__(self, task: GroundTask, space: StateSpace | None = None):
        self.task = task
        self.space = space
        self.space_states = frozenset(space.states) if space is not None else frozenset()
        self.successors = Successors(skill_moves(task))
        self.good: set[int] = set()
        self.bad: set[int] = set()

    def __contains__(self, state: int) -> bool:
        return self.recoverable(state)

    def recoverable(self, state: int) -> bool:
        if self.space is not None and state in self.space.recoverable:
            return True
        if state in self.good:
            return True
        if state in self.bad or self.task.goal_impossible:
            return False
        if state in self.space_states:
            return False
        return self._search(state)

    def _distance(self, state: int) -> int:
        task = self.task
        return bin((task.goal_pos & ~state) | (task.goal_neg & state)).count("1")

    def _search(self, state: int) -> bool:
        task, good, bad = self.task, self.good, self.bad
        parent: dict[int, int | None] = {state: None}
        heap = [(self._distance(state), 0, state)]
        pushed = 1
        while heap:
            _, _, current = heapq.heappop(heap)
            if current in good or task.goal_holds(current) or (
                    self.space is not None and current in self.space.recoverable):
                node: int | None = current
                while node is not None:
                    good.add(node)
                    node = parent[node]
                return True
            for nxt in self.successors(current):
                if nxt not in parent and nxt not in bad:
                    parent[nxt] = current
                    heapq.heappush(heap, (self._distance(nxt), pushed, nxt))
                    pushed += 1
        bad.update(parent)
        return False
