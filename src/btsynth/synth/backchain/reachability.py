"""What can be true, and together, in the world: relaxed costs, h2 mutexes, exact recoverability.

- `relaxed_costs`: additive delete-relaxation costs of every atom from a state (skills only);
  an atom with infinite cost cannot become true from that state (proof of unreachability).
- `mutexes`: h2 reachability (Haslum & Geffner) over every way the world can change (skill
  successes, declared failure outcomes, disturbances): pairs of atoms that are never true
  together in any state reachable from the initial state. Negative preconditions are ignored,
  which only adds pairs, so every reported mutex is sound.
- `goal_reachable`: exact breadth-first search over world states with the skills.
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Sequence
from typing import NamedTuple

from btsynth.errors import LimitReached
from btsynth.synth.backchain.literals import bits
from btsynth.task.ground import GroundTask

INF = float("inf")


class Budget:
    """Search limits of one synthesis call: a node count and a deadline (owned by the caller)."""

    def __init__(self, max_nodes: int, timeout: float | None):
        self.max_nodes = max_nodes
        self.timeout = timeout
        self.deadline = None if timeout is None else time.monotonic() + timeout
        self.spent = 0

    def spend(self, nodes: int = 1) -> None:
        self.spent += nodes
        if self.spent > self.max_nodes:
            raise LimitReached(f"search limit reached: more than {self.max_nodes} search nodes "
                               "(raise `max_search_nodes`)", "max_search_nodes")
        if self.deadline is not None and self.spent % 64 == 0 and time.monotonic() > self.deadline:
            raise LimitReached(f"search limit reached: `timeout` after {self.timeout:g} s",
                               "timeout")


class Transition(NamedTuple):
    """One way the world can change: preconditions (positive part) and effects."""

    pre: int
    add: int
    delete: int


def world_transitions(task: GroundTask) -> tuple[Transition, ...]:
    """Skill successes, declared failure outcomes and disturbances, in task order."""
    out = [Transition(s.pre_pos, s.add, s.delete) for s in task.skills]
    out += [Transition(s.pre_pos, f.add, f.delete) for s in task.skills for f in s.failures]
    out += [Transition(d.pre_pos, d.add, d.delete) for d in task.disturbances]
    return tuple(out)


SkillMasks = tuple[tuple[int, int, int, int, float], ...]


def skill_masks(task: GroundTask) -> SkillMasks:
    """Per skill: (add, delete, pre_pos, pre_neg, cost)."""
    return tuple((s.add, s.delete, s.pre_pos, s.pre_neg, s.cost) for s in task.skills)


def relaxed_costs(task: GroundTask, state: int) -> tuple[float, ...]:
    """h_add cost of every atom from `state` under the delete relaxation (skills only)."""
    n = len(task.atoms)
    cost = [0.0 if state >> i & 1 else INF for i in range(n)]
    skills = [(bits(s.pre_pos), bits(s.add), s.cost) for s in task.skills]
    changed = True
    while changed:
        changed = False
        for pre, add, skill_cost in skills:
            total = 0.0
            for p in pre:
                total += cost[p]
                if total == INF:
                    break
            if total == INF:
                continue
            reached = total + skill_cost
            for a in add:
                if reached < cost[a]:
                    cost[a] = reached
                    changed = True
    return tuple(cost)


def conjunction_cost(costs: tuple[float, ...], pos: int) -> float:
    """h_add of a conjunction's positive part."""
    return sum(costs[i] for i in bits(pos))


class Mutexes(NamedTuple):
    reachable: int  # atoms true in some reachable state
    partners: tuple[int, ...]  # partners[p]: atoms that may be true together with p (p included)

    def consistent(self, pos: int, neg: int) -> bool:
        """Whether some reachable state may satisfy the conjunction (pos true, neg false)."""
        if pos & neg or pos & ~self.reachable:
            return False
        for p in bits(pos):
            if pos & ~self.partners[p]:
                return False
        return True


def mutexes(task: GroundTask, starts: tuple[int, ...] | None = None) -> Mutexes:
    """h2 pairs reachable from the start states (default: the initial state) over every way
    the world can change."""
    starts = (task.initial,) if starts is None else starts
    return h2(len(task.atoms), world_transitions(task), starts)


def skill_mutexes(task: GroundTask, skills: frozenset[int]) -> Mutexes:
    """h2 pairs reachable from the initial state by the success outcomes of `skills` alone.

    Sound for a search that only follows those skills from the initial state (a regression
    chain over them): a state such a chain passes through is reachable this way. It has at
    least the pairs of `mutexes(task)` (fewer transitions, same start), and costs time in
    proportion to the skills, not the world."""
    transitions = [Transition(task.skills[k].pre_pos, task.skills[k].add, task.skills[k].delete)
                   for k in sorted(skills)]
    return h2(len(task.atoms), transitions, (task.initial,))


def h2(atom_count: int, transitions: Sequence[Transition], starts: tuple[int, ...]) -> Mutexes:
    """The least fixpoint of h2 reachability (Haslum & Geffner) over `transitions` from the
    start states, by a worklist: a transition is evaluated again only when the partners of
    one of its preconditions grew (or, without preconditions, when a new atom became
    reachable). `partners` stays symmetric throughout, and every new pair is recorded once:
    the work is proportional to the pairs found, not to passes over every transition.

    A transition whose preconditions are pairwise reachable makes each added atom p reachable
    together with the other added atoms and with every atom that may hold together with all
    its preconditions and that it neither adds nor deletes (that survives it)."""
    reach = 0
    partners = [0] * atom_count
    for state in starts:
        reach |= state
        for p in bits(state):
            partners[p] |= state
    prepared = []
    users: list[list[int]] = [[] for _ in range(atom_count)]
    free: list[int] = []
    for j, t in enumerate(transitions):
        pre_bits = bits(t.pre)
        prepared.append((t.pre, pre_bits, t.add, bits(t.add), t.add | t.delete))
        for r in pre_bits:
            users[r].append(j)
        if not pre_bits:
            free.append(j)
    queued = [True] * len(prepared)
    work = deque(range(len(prepared)))
    while work:
        j = work.popleft()
        queued[j] = False
        pre, pre_bits, add, add_bits, touched = prepared[j]
        compatible = reach
        for r in pre_bits:
            known = partners[r]
            if pre & ~known:
                break  # two preconditions never hold together (yet)
            compatible &= known
        else:
            survivors = compatible & ~touched
            together = add | survivors
            has_every_add = reach
            for p in add_bits:
                has_every_add &= partners[p]
            grown = []
            for p in add_bits:
                if together & ~partners[p]:
                    partners[p] |= together
                    grown.append(p)
            for q in bits(survivors & ~has_every_add):  # q gains some added atom
                partners[q] |= add
                grown.append(q)
            if add & ~reach:
                reach |= add
                for k in free:
                    if not queued[k]:
                        queued[k] = True
                        work.append(k)
            for x in grown:
                for k in users[x]:
                    if not queued[k]:
                        queued[k] = True
                        work.append(k)
    return Mutexes(reach, tuple(partners))


def goal_reachable(task: GroundTask, state: int, budget: Budget) -> bool:
    """Exact: can the skills bring the world from `state` to the goal?"""
    if task.goal_impossible:
        return False
    if task.goal_holds(state):
        return True
    seen = {state}
    frontier = deque([state])
    while frontier:
        current = frontier.popleft()
        for skill in task.skills:
            if not skill.applicable(current):
                continue
            nxt = skill.apply(current)
            if nxt in seen:
                continue
            if task.goal_holds(nxt):
                return True
            budget.spend()
            seen.add(nxt)
            frontier.append(nxt)
    return False
