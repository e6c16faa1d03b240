"""The ground state graph of a task: which world states exist and which are recoverable.

The verifier needs two facts about world states that do not depend on any tree: the states
the closed loop can ever see (the start set of `--from all`: reachable from the initial
state by skill successes, declared failure outcomes and disturbances, as the regime allows),
and the states from which the goal can still be reached with the domain's skills
(recoverable, docs/design.md §6). One breadth-first search over integer bitsets gives both.
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from functools import cached_property
from itertools import compress

from btsynth.common import Failures
from btsynth.errors import LimitReached
from btsynth.progress import Progress, Step
from btsynth.task.ground import GroundTask, set_bits

Move = tuple[int, int, int, int]  # (pre_pos, pre_neg, add, delete)
PROGRESS_EVERY = 0x10000  # world states found between two progress reports (65,536)


def skill_moves(task: GroundTask) -> tuple[Move, ...]:
    return tuple(sorted({(s.pre_pos, s.pre_neg, s.add, s.delete) for s in task.skills}))


def other_moves(task: GroundTask, failures: str, disturbances: bool) -> tuple[Move, ...]:
    """World changes besides skill successes: failure outcomes, disturbances."""
    moves = set()
    if failures != Failures.NONE:
        moves |= {(s.pre_pos, s.pre_neg, f.add, f.delete) for s in task.skills
                  for f in s.failures}
    if disturbances:
        moves |= {(d.pre_pos, d.pre_neg, d.add, d.delete) for d in task.disturbances}
    return tuple(sorted(moves))


class Successors:
    """The states one move away from a state.

    Moves are bucketed by one *key* atom of their positive preconditions (the one that is a
    key candidate of the fewest moves), and buckets are indexed by 8-atom chunks of the
    state: for each chunk that holds a key, `table[byte]` lists the moves whose key atom is
    set in that byte of the state. A state is then checked only against the moves whose
    key atom it makes true (on blocksworld with 7 blocks: about 10 of 98 moves). Moves
    without positive preconditions are always checked. The successors come in a fixed
    order (moves without positive preconditions first, then by key atom), which callers
    do not depend on: they compute sets.
    """

    def __init__(self, moves: Iterable[Move]) -> None:
        self.moves = tuple(moves)
        always, keyed = _bucket_moves(self.moves)
        self.always = tuple((p, n, ~d, a) for p, n, a, d in always)
        self.chunks = tuple((k, _byte_table(bucket)) for k, bucket in sorted(keyed.items()))
        self.n_bytes = max((k for k, _ in self.chunks), default=-1) + 1
        self.low_bytes = (1 << (8 * self.n_bytes)) - 1  # the bits the chunks cover

    def __bool__(self) -> bool:
        return bool(self.moves)

    def __call__(self, state: int) -> list[int]:
        # (called once per state of a state space: the comprehension only when it has work)
        out = [(state & keep) | add for pre_pos, pre_neg, keep, add in self.always
               if state & pre_pos == pre_pos and not state & pre_neg] if self.always else []
        data = (state & self.low_bytes).to_bytes(self.n_bytes, "little")
        for k, table in self.chunks:
            byte = data[k]
            if byte:
                for pre_pos, pre_neg, keep, add in table[byte]:
                    if state & pre_pos == pre_pos and not state & pre_neg:
                        out.append((state & keep) | add)
        return out


def _bucket_moves(moves: tuple[Move, ...]) -> tuple[list[Move], dict[int, list[tuple]]]:
    """(moves without a positive precondition, {chunk: [(key bit in chunk, move)]})."""
    uses: dict[int, int] = {}
    for pre_pos, _, _, _ in moves:
        for bit in set_bits(pre_pos):
            uses[bit] = uses.get(bit, 0) + 1
    always: list[Move] = []
    keyed: dict[int, list[tuple]] = {}
    for move in moves:
        bits = set_bits(move[0])
        if not bits:
            always.append(move)
            continue
        key = min(bits, key=lambda b: (uses[b], b))
        keyed.setdefault(key // 8, []).append((key % 8, move))
    return always, keyed


def _byte_table(bucket: list[tuple]) -> tuple[tuple, ...]:
    """byte value -> the moves of `bucket` whose key bit is set in it, in bucket order."""
    return tuple(tuple((p, n, ~d, a) for bit, (p, n, a, d) in bucket if byte >> bit & 1)
                 for byte in range(256))


@dataclass(frozen=True)
class StateSpace:
    states: tuple[int, ...]  # sorted: every state reachable from the seeds
    recoverable: frozenset[int]  # those from which skill successes can reach the goal


def state_space(task: GroundTask, failures: str = Failures.NONE, disturbances: bool = False,
                seeds: Iterable[int] | None = None, max_states: int | None = None,
                deadline: float | None = None,
                too_many: Callable[[int], LimitReached] | None = None,
                progress: Progress | None = None) -> StateSpace:
    """States reachable from `seeds` (default: the initial state) and which are recoverable.

    States get dense ids in discovery order; skill predecessors are kept per id, and the
    recoverable states are those marked by a backward search from the goal states.
    LimitReached when more than `max_states` states are found, or at `deadline`
    (time.monotonic()), before the enumeration can exhaust memory; `too_many(max_states)`
    is the error for the first, in the words of the caller's limit (default: the
    verifier's `max_configurations`). `progress` hears about every PROGRESS_EVERY states
    found how many there are so far (the total is not known ahead: `Step.total` is 0)."""
    by_skill = Successors(skill_moves(task))
    by_other = Successors(other_moves(task, failures, disturbances))
    index: dict[int, int] = {}
    states: list[int] = []
    for seed in ((task.initial,) if seeds is None else seeds):
        if seed not in index:
            index[seed] = len(states)
            states.append(seed)
    preds: list[list[int]] = [[] for _ in states]  # skill predecessors, by id
    has_other = bool(by_other)
    next_report = PROGRESS_EVERY
    i = 0
    while i < len(states):
        if not i & 0xFFF:
            _check_bounds(len(states), max_states, deadline, too_many)
            if progress is not None and len(states) >= next_report:
                progress(Step(len(states), 0, f"{len(states):,} world states enumerated"))
                next_report = len(states) + PROGRESS_EVERY
        state = states[i]
        for nxt in by_skill(state):
            j = index.get(nxt)
            if j is None:
                index[nxt] = len(states)
                states.append(nxt)
                preds.append([i])
            else:
                preds[j].append(i)
        for nxt in by_other(state) if has_other else ():
            if nxt not in index:
                index[nxt] = len(states)
                states.append(nxt)
                preds.append([])
        i += 1
    _check_bounds(len(states), max_states, deadline, too_many)
    good = bytearray(len(states))
    goal_pos, goal_neg = task.goal_pos, task.goal_neg  # task.goal_holds, without two calls
    stack = [] if task.goal_impossible else [
        j for j, state in enumerate(states) if state & goal_pos == goal_pos
        and not state & goal_neg]
    for j in stack:
        good[j] = 1
    while stack:
        for p in preds[stack.pop()]:
            if not good[p]:
                good[p] = 1
                stack.append(p)
    recoverable_states = frozenset(compress(states, good))
    states.sort()
    return StateSpace(tuple(states), recoverable_states)


def _too_many_to_verify(max_states: int) -> LimitReached:
    return LimitReached(f"limit reached: more than {max_states:,} reachable world states "
                        "(raise `max_configurations`, or start `from` init)",
                        "max_configurations")


def _check_bounds(found: int, max_states: int | None, deadline: float | None,
                  too_many: Callable[[int], LimitReached] | None = None) -> None:
    if max_states is not None and found > max_states:
        raise (too_many or _too_many_to_verify)(max_states)
    if deadline is not None and time.monotonic() > deadline:
        raise LimitReached(f"limit reached: `timeout` ran out after enumerating {found:,} "
                           "world states", "timeout")


def reachable_states(task: GroundTask, failures: str = Failures.NONE,
                     disturbances: bool = False, seeds: Iterable[int] | None = None,
                     max_states: int | None = None,
                     deadline: float | None = None) -> tuple[int, ...]:
    """The world states reachable from `seeds` (default: the initial state), sorted: the
    start set of `--from all`. The same states as `state_space`, without the predecessors
    it keeps for recoverability (half its time); LimitReached as there."""
    successors = Successors(sorted(set(skill_moves(task) + other_moves(task, failures,
                                                                        disturbances))))
    found = {task.initial} if seeds is None else set(seeds)
    stack = list(found)
    visited = 0
    while stack:
        if not visited & 0xFFF:
            _check_bounds(len(found), max_states, deadline)
        visited += 1
        for state in successors(stack.pop()):
            if state not in found:
                found.add(state)
                stack.append(state)
    _check_bounds(len(found), max_states, deadline)
    return tuple(sorted(found))


def recoverable(task: GroundTask, states: Iterable[int], max_states: int | None = None,
                deadline: float | None = None) -> frozenset[int]:
    """Those of `states` (and of their successors) from which the skills can reach the goal.
    LimitReached beyond `max_states` states or at `deadline` (time.monotonic())."""
    return state_space(task, Failures.NONE, False, states, max_states, deadline).recoverable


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

    def __init__(self, task: GroundTask, space: StateSpace | None = None,
                 max_states: int | None = None, deadline: float | None = None):
        self.task = task
        self.space = space
        self.max_states = max_states  # per search; LimitReached beyond it
        self.deadline = deadline  # time.monotonic(); LimitReached after it
        self.space_recoverable = space.recoverable if space is not None else frozenset()
        self.good: set[int] = set()
        self.bad: set[int] = set()

    # Built on first use: with a space whose every state is recoverable (or from which no
    # state outside is asked) the verifier needs neither.
    @cached_property
    def space_states(self) -> frozenset[int]:
        return frozenset(self.space.states) if self.space is not None else frozenset()

    @cached_property
    def successors(self) -> Successors:
        return Successors(skill_moves(self.task))

    def __contains__(self, state: int) -> bool:
        return self.recoverable(state)

    def recoverable(self, state: int) -> bool:
        if state in self.space_recoverable or state in self.good:
            return True
        if state in self.bad or self.task.goal_impossible:
            return False
        if state in self.space_states:
            return False
        return self._search(state)

    def of(self, states: Iterable[int]) -> dict[int, bool]:
        """`recoverable` for each distinct state of `states` (those of the space are
        looked up in one pass; only the others are searched)."""
        distinct = set(states)
        if self.space is None:
            return {state: self.recoverable(state) for state in distinct}
        good = self.space.recoverable
        inside = distinct & self.space_states
        known = {state: state in good for state in inside}
        known.update((state, self.recoverable(state)) for state in distinct - inside)
        return known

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
            if current in good or task.goal_holds(current) or current in self.space_recoverable:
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
            if not pushed & 0xFFF:
                _check_bounds(len(parent), None, self.deadline)
            if self.max_states is not None and pushed > self.max_states:
                raise LimitReached(
                    f"limit reached: deciding whether ({task.describe(state)}) is "
                    f"recoverable took more than {self.max_states:,} world states")
        bad.update(parent)
        return False
