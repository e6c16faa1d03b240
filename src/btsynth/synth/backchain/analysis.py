"""What backward chaining knows about a ground world whatever the goal, computed on first use
and kept for every goal of the same world (the tasks of a domain's task list).

A world is the ground task without its goal: atoms, skills, disturbances, initial state.
`WorldAnalysis(task)` answers, each computed at most once:
- `mutexes`: h2 pairs over every way the world changes (they do not depend on the goal);
  only computed when a synthesis needs them (a search over every skill, a complete
  regression, atom-level chaining, contingencies), which a goal whose relevant skills reach
  it does not;
- `chain_mutexes(skills)`: h2 pairs over the success outcomes of some skills (the ones
  relevant to a goal), remembered per set of skills: what a chain search over those skills
  prunes with, computed in time proportional to them;
- `achievers_of(index, positive)`: the skills that make one literal true, and `deleters`;
- `costs_from(state)`: h_add of every atom from a state, and `supports_from(state)`: each
  atom's relaxed plan (for the FF estimate `relaxed_plan_cost`, and its fast form
  `relaxed_plan_estimate`), both remembered per state.

Everything a synthesis call needs that depends on the goal (relevance, the search itself)
is computed by that call alone; `synthesize(task, analysis=...)` reuses the rest.
"""

from __future__ import annotations

import heapq
from collections.abc import Callable
from functools import cached_property, partial

from btsynth.synth.backchain.literals import bits
from btsynth.synth.backchain.reachability import (
    INF,
    Mutexes,
    mutexes,
    skill_masks,
    skill_mutexes,
)
from btsynth.task.ground import GroundTask, set_bits


class WorldAnalysis:
    def __init__(self, task: GroundTask):
        self.atoms, self.skills = task.atoms, task.skills
        self.disturbances, self.initial = task.disturbances, task.initial
        self._task = task
        self._chain_mutexes: dict[frozenset[int], Mutexes] = {}
        self._costs: dict[int, tuple[float, ...]] = {}
        self._supports: dict[int, tuple[frozenset[int] | None, ...]] = {}
        self._plan_masks: dict[int, tuple[int | None, ...]] = {}
        self._pre = tuple(bits(s.pre_pos) for s in task.skills)
        self._add = tuple(bits(s.add) for s in task.skills)
        self.skill_masks = skill_masks(task)  # what the regression search reads per skill
        self.skill_objects = tuple(frozenset(s.args) for s in task.skills)

    def serves(self, task: GroundTask) -> bool:
        """Whether `task` has this world (it may have another goal)."""
        return task.atoms is self.atoms and task.skills is self.skills and \
            task.disturbances is self.disturbances and task.initial == self.initial

    @property
    def knows_mutexes(self) -> bool:
        """Whether the world's h2 pairs have been computed (some synthesis needed them)."""
        return "mutexes" in self.__dict__

    @cached_property
    def mutexes(self) -> Mutexes:
        return mutexes(self._task)

    def chain_mutexes(self, skills: frozenset[int]) -> Mutexes:
        """h2 pairs reachable from the initial state by the success outcomes of `skills`
        (`reachability.skill_mutexes`), remembered per set of skills."""
        found = self._chain_mutexes.get(skills)
        if found is None:
            found = self._chain_mutexes[skills] = skill_mutexes(self._task, skills)
        return found

    @cached_property
    def _achievers(self) -> tuple[tuple[tuple[int, ...], ...], tuple[tuple[int, ...], ...]]:
        """(per atom the skills that add it, per atom the skills that delete it)."""
        n = len(self.atoms)
        adders: list[list[int]] = [[] for _ in range(n)]
        deleters: list[list[int]] = [[] for _ in range(n)]
        for k, skill in enumerate(self.skills):
            for i in self._add[k]:
                adders[i].append(k)
            for i in bits(skill.delete):
                deleters[i].append(k)
        return tuple(map(tuple, adders)), tuple(map(tuple, deleters))

    @property
    def adders(self) -> tuple[tuple[int, ...], ...]:
        """Per atom: the skills whose success makes it true, in task order."""
        return self._achievers[0]

    @property
    def deleters(self) -> tuple[tuple[int, ...], ...]:
        """Per atom: the skills whose success makes it false, in task order."""
        return self._achievers[1]

    def preconditions(self, k: int) -> tuple[int, ...]:
        """The positive precondition atoms of skill k."""
        return self._pre[k]

    def achievers_of(self, index: int, positive: bool) -> tuple[int, ...]:
        return self.adders[index] if positive else self.deleters[index]

    def costs_from(self, state: int) -> tuple[float, ...]:
        """h_add of every atom from `state` (skills only), remembered per state."""
        if state not in self._costs:
            self._costs[state] = self._relaxed(state, sum)
        return self._costs[state]

    def supports_from(self, state: int) -> tuple[frozenset[int] | None, ...]:
        """Per atom: the skills of its relaxed plan from `state` (each atom supported by its
        cheapest achiever under h_add, and that achiever's preconditions in turn); None when
        the atom cannot become true. Remembered per state."""
        if state not in self._supports:
            self._supports[state] = self._relaxed_plans(state)
        return self._supports[state]

    def relaxed_plan_estimate(self, state: int) -> Callable[[int], float]:
        """`relaxed_plan_cost(state, pos)` as a function of `pos`, fast: each atom's relaxed
        plan as a bitmask of skills, and, when every skill cost is a whole number (sums of
        them are exact in floating point), the union's cost counted per cost value."""
        by_cost = self._skills_by_cost
        if by_cost is None:
            return partial(self.relaxed_plan_cost, state)
        if state not in self._plan_masks:
            self._plan_masks[state] = tuple(
                None if support is None else sum(1 << k for k in support)
                for support in self.supports_from(state))
        masks = self._plan_masks[state]

        known: dict[int, float] = {}  # many conditions of one search share their atoms

        def estimate(pos: int) -> float:
            found = known.get(pos)
            if found is not None:
                return found
            used = 0
            for i in set_bits(pos):
                mask = masks[i]
                if mask is None:
                    known[pos] = INF
                    return INF
                used |= mask
            total = 0.0
            for cost, skills in by_cost:
                total += cost * (used & skills).bit_count()
            known[pos] = total
            return total
        return estimate

    @cached_property
    def _skills_by_cost(self) -> tuple[tuple[float, int], ...] | None:
        """(cost, bitmask of the skills of that cost) per cost value, cheapest first; None
        when some cost is not a whole number."""
        costs = [s.cost for s in self.skills]
        if not all(float(c).is_integer() for c in costs):
            return None
        groups: dict[float, int] = {}
        for k, c in enumerate(costs):
            groups[c] = groups.get(c, 0) | 1 << k
        return tuple(sorted(groups.items()))

    def relaxed_plan_cost(self, state: int, pos: int) -> float:
        """The FF estimate of a conjunction from `state`: the cost of the union of its atoms'
        relaxed plans, each skill counted once (h_add counts a shared skill once per atom)."""
        supports = self.supports_from(state)
        used: set[int] = set()
        for i in bits(pos):
            support = supports[i]
            if support is None:
                return INF
            used |= support
        return sum(self.skills[k].cost for k in used)

    def _relaxed_plans(self, state: int) -> tuple[frozenset[int] | None, ...]:
        costs = self.costs_from(state)
        best: list[int | None] = [None] * len(self.atoms)
        for k, skill in enumerate(self.skills):
            reached = sum(costs[p] for p in self._pre[k]) + skill.cost
            for a in self._add[k]:
                if costs[a] > 0 and reached == costs[a] and best[a] is None:
                    best[a] = k
        supports: list[frozenset[int] | None] = [None] * len(self.atoms)
        for i in sorted(range(len(self.atoms)), key=lambda i: (costs[i], i)):
            chosen = best[i]
            if costs[i] == 0:
                supports[i] = frozenset()
            elif costs[i] < INF and chosen is not None:
                found: set[int] = {chosen}
                for p in self._pre[chosen]:
                    found |= supports[p] or frozenset()
                supports[i] = frozenset(found)
        return tuple(supports)

    def _relaxed(self, state: int, combine) -> tuple[float, ...]:
        """Delete-relaxed costs by a Dijkstra-style sweep: a skill fires once the last of its
        preconditions is settled; its cost is `combine` of theirs plus its own."""
        n = len(self.atoms)
        cost = [INF] * n
        waiting = [len(pre) for pre in self._pre]
        users: list[list[int]] = [[] for _ in range(n)]
        for k, pre in enumerate(self._pre):
            for i in pre:
                users[i].append(k)
        queue: list[tuple[float, int]] = []
        for i in bits(state):
            cost[i] = 0.0
            queue.append((0.0, i))
        heapq.heapify(queue)
        free = [k for k, pre in enumerate(self._pre) if not pre]
        for k in free:
            self._fire(k, 0.0, cost, queue)
        settled = [False] * n
        while queue:
            c, i = heapq.heappop(queue)
            if settled[i] or c > cost[i]:
                continue
            settled[i] = True
            for k in users[i]:
                waiting[k] -= 1
                if waiting[k] == 0:
                    reached = combine([cost[p] for p in self._pre[k]])
                    self._fire(k, reached, cost, queue)
        return tuple(cost)

    def _fire(self, k: int, reached: float, cost: list[float], queue) -> None:
        total = reached + self.skills[k].cost
        for a in self._add[k]:
            if total < cost[a]:
                cost[a] = total
                heapq.heappush(queue, (total, a))


def analysis_for(task: GroundTask, analysis: WorldAnalysis | None) -> WorldAnalysis:
    """`analysis` when it is about the task's world, else a fresh one."""
    if analysis is not None and analysis.serves(task):
        return analysis
    return WorldAnalysis(task)
