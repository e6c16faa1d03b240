"""Conjunction-level regression (BT Expansion, Cai et al. 2021; cost-ordered as OBTEA, 2024).

A condition is a conjunction of literals (positive and negative masks). Regressing condition
c through skill a gives c' = pre(a) ∪ (c minus eff(a)); it is valid only when a undoes nothing
in c, contributes something to c, and c' is consistent (no literal both ways, no h2 mutex
pair). Every state satisfying c' reaches a state satisfying c by running a.

The search is best-first on cost to the goal (plus, when a start state is given, twice the
h_add estimate of the cost from the start: weighted A*, a working chain rather than the
cheapest one). With `cheapest=True` it is A* proper (weight 1) with the FF estimate: the
cost of a relaxed plan from the start to the condition, each skill counted once, from
supporters computed once per world. The estimate may overestimate, so the chain is cheap,
not proven cheapest (`benchmarks/household.py` compares it with an optimal planner: equal
on 118 of the 120 household tasks, at most 4 % above on the other two).
A condition that contains an already expanded condition is skipped (subsumption: the
smaller one covers every state the larger one does).

The tree (docs/design.md §4): `ReactiveFallback(goal, KeepRunningUntilFailure(ReactiveFallback(
RSeq(c'_1, a_1), RSeq(c'_2, a_2), ...)))` with the steps in expansion order, so that each
step's action leads to a condition checked to its left. The KeepRunningUntilFailure turns an
intermediate step's SUCCESS into RUNNING: the root returns SUCCESS only when the goal holds.
"""

from __future__ import annotations

import heapq
from collections.abc import Callable
from functools import partial
from typing import NamedTuple

from btsynth.bt.nodes import Node, control
from btsynth.synth import idioms as build
from btsynth.synth.backchain.analysis import WorldAnalysis
from btsynth.synth.backchain.literals import (
    GLit,
    action_node,
    bits,
    conjunction_node,
    conjunction_text,
    lits_of,
)
from btsynth.synth.backchain.reachability import (
    INF,
    Budget,
    Mutexes,
    conjunction_cost,
    relaxed_costs,
    skill_masks,
)
from btsynth.task.ground import GroundTask

# Weight of the h_add estimate when searching for a chain from a start state: weighted A*
# finds a working (not necessarily cheapest) chain with far fewer expansions.
HEURISTIC_WEIGHT = 2.0


class Condition(NamedTuple):
    pos: int
    neg: int

    def holds(self, state: int) -> bool:
        return state & self.pos == self.pos and not state & self.neg

    def within(self, other: Condition) -> bool:
        """Whether every literal of self is also in other (self covers other's states)."""
        return not (self.pos & ~other.pos) and not (self.neg & ~other.neg)

    def lits(self) -> tuple[GLit, ...]:
        return lits_of(self.pos, self.neg)


class Step(NamedTuple):
    """Run `skill` when `condition` holds; it brings the world into `leads_to`."""

    condition: Condition
    skill: int
    leads_to: Condition
    cost_to_goal: float


class Regression(NamedTuple):
    goal: Condition
    steps: tuple[Step, ...]  # in expansion order: nearest the goal first
    covers_start: bool  # the start state satisfies the goal or some step's condition
    expanded: int
    exhausted: bool  # the whole regression space was searched


_Index = tuple[tuple[int, ...], ...]
_Key = tuple[int, int]  # a condition as (pos, neg) inside the search


def regress(task: GroundTask, c: Condition, k: int) -> Condition | None:
    """c' = pre(a) ∪ (c minus eff(a)), or None when a is not relevant or not valid for c."""
    s = task.skills[k]
    found = _regressed(c.pos, c.neg, s.add, s.delete, s.pre_pos, s.pre_neg)
    return None if found is None else Condition(*found)


def _regressed(pos: int, neg: int, add: int, delete: int, pre_pos: int,
               pre_neg: int) -> _Key | None:
    """`regress` on masks."""
    if not (add & pos or delete & neg):
        return None  # contributes nothing to c
    if delete & pos or add & neg:
        return None  # undoes part of c
    pos2 = pre_pos | (pos & ~add)
    neg2 = pre_neg | (neg & ~delete)
    if pos2 & neg2:
        return None
    return pos2, neg2


def _relevant_index(task: GroundTask) -> tuple[_Index, _Index]:
    """Per atom: skills that make it true, and skills that make it false."""
    n = len(task.atoms)
    adders: list[list[int]] = [[] for _ in range(n)]
    deleters: list[list[int]] = [[] for _ in range(n)]
    for k, skill in enumerate(task.skills):
        for i in bits(skill.add):
            adders[i].append(k)
        for i in bits(skill.delete):
            deleters[i].append(k)
    return tuple(map(tuple, adders)), tuple(map(tuple, deleters))


class _Within:
    """An atom -> skills index restricted to some skills, each atom's entry filtered once."""

    def __init__(self, index: _Index, skills: frozenset[int]):
        self.index, self.skills = index, skills
        self.filtered: dict[int, tuple[int, ...]] = {}

    def __getitem__(self, atom: int) -> tuple[int, ...]:
        found = self.filtered.get(atom)
        if found is None:
            found = self.filtered[atom] = tuple(k for k in self.index[atom] if k in self.skills)
        return found


def _literal_codes(pos: int, neg: int) -> list[int]:
    """A condition's literals as sorted integer codes (2i: atom i true, 2i+1: false)."""
    return sorted([2 * i for i in bits(pos)] + [2 * i + 1 for i in bits(neg)])


class _Closed:
    """Expanded conditions, indexed by their two lowest literals for fast subsumption tests:
    a condition d is within c only if d's two lowest literals are a pair of c's literals.
    `by_first[a][b]` holds the conditions whose lowest literals are a and b (b = -1: a alone)."""

    def __init__(self) -> None:
        self.by_first: dict[int, dict[int, list[_Key]]] = {}
        self.empty = False

    def add(self, pos: int, neg: int, codes: list[int]) -> None:
        """Remember (pos, neg), whose `_literal_codes` are `codes`."""
        if not codes:
            self.empty = True
            return
        second = codes[1] if len(codes) > 1 else -1
        self.by_first.setdefault(codes[0], {}).setdefault(second, []).append((pos, neg))

    def subsumes(self, pos: int, neg: int, codes: list[int]) -> bool:
        """Whether an expanded condition is within (pos, neg), whose `_literal_codes` are
        `codes`."""
        if self.empty:
            return True
        by_first = self.by_first
        for i, first in enumerate(codes):
            seconds = by_first.get(first)
            if seconds is None:
                continue
            for second in (-1, *codes[i + 1:]):
                for d_pos, d_neg in seconds.get(second, ()):
                    if not (d_pos & ~pos or d_neg & ~neg):
                        return True
        return False


def _partners_of_all(atoms: int, partners: tuple[int, ...]) -> int:
    """The atoms that may hold together with each of `atoms` (h2)."""
    found = -1
    for p in bits(atoms):
        found &= partners[p]
    return found


def search(task: GroundTask, goal: Condition, mutex: Mutexes, budget: Budget, *,
           start: int | None = None, analysis: WorldAnalysis | None = None,
           cheapest: bool = False, skills: frozenset[int] | None = None) -> Regression:
    """Regress from `goal`. With `start`: stop at the first condition the start satisfies and
    keep only the chain from it to the goal (`cheapest`: A*, see above). Without:
    expand everything (complete). `analysis` (of the task's world) saves recomputing the
    skill index and the cost estimates; `skills` restricts the search to those skills.

    Each expansion regresses the condition through every skill that adds one of its positive
    atoms or deletes one of its negative ones, in skill order (`regress`); a result
    is kept when it is new, consistent (with `analysis`: only the pairs with the atoms it
    gains are checked, the condition it came from being consistent; what may hold with all
    the atoms gained is remembered per set of atoms), cheaper than any path to
    it so far and, with a start, not proven unreachable from it."""
    adders: _Index | _Within
    deleters: _Index | _Within
    if analysis is not None:
        adders, deleters = analysis.adders, analysis.deleters
    else:
        adders, deleters = _relevant_index(task)
    if skills is not None:
        adders, deleters = _Within(adders, skills), _Within(deleters, skills)
    estimate: Callable[[int], float] | None = None
    if start is not None and cheapest:
        estimate = (analysis or WorldAnalysis(task)).relaxed_plan_estimate(start)
    elif start is not None:
        costs = analysis.costs_from(start) if analysis is not None \
            else relaxed_costs(task, start)
        estimate = partial(conjunction_cost, costs)
    weight = 1.0 if cheapest else HEURISTIC_WEIGHT
    if start is not None and not mutex.consistent(goal.pos, goal.neg):
        return Regression(goal, (), False, 0, True)  # no state the skills reach holds it
    effects = analysis.skill_masks if analysis is not None else skill_masks(task)
    reachable, partners = mutex.reachable, mutex.partners
    gains_only = analysis is not None
    with_all: dict[int, int] = {}  # atoms a skill gains -> what may hold with all of them
    closed = _Closed()
    root: _Key = (goal.pos, goal.neg)
    best_g: dict[_Key, float] = {root: 0.0}
    parent: dict[_Key, tuple[_Key, int]] = {}
    order: list[_Key] = []
    done: set[_Key] = set()
    counter = 0
    queue: list[tuple[float, float, int, _Key, float]] = [(0.0, 0.0, 0, root, 0.0)]
    while queue:
        _, _, _, c, g = heapq.heappop(queue)
        pos, neg = c
        if g > best_g.get(c, INF):
            continue
        codes = _literal_codes(pos, neg)
        if closed.subsumes(pos, neg, codes):
            continue
        closed.add(pos, neg, codes)
        done.add(c)
        order.append(c)
        if start is not None and start & pos == pos and not start & neg:
            return _chain(goal, c, parent, best_g, len(order))
        relevant: set[int] = set()
        for i in bits(pos):
            relevant.update(adders[i])
        for i in bits(neg):
            relevant.update(deleters[i])
        for k in sorted(relevant):
            add, delete, pre_pos, pre_neg, cost = effects[k]
            c2 = _regressed(pos, neg, add, delete, pre_pos, pre_neg)
            if c2 is None or c2 in done:
                continue
            pos2, neg2 = c2
            if pos2 & ~reachable:
                continue
            if gains_only:
                gained = pre_pos & ~pos
                if gained:
                    compatible = with_all.get(gained)
                    if compatible is None:
                        compatible = with_all[gained] = _partners_of_all(gained, partners)
                    if pos2 & ~compatible:
                        continue
            elif not mutex.consistent(pos2, neg2):
                continue
            g2 = g + cost
            if g2 >= best_g.get(c2, INF):
                continue
            h = 0.0
            if estimate is not None:
                h = estimate(pos2)
                if h == INF:
                    continue  # no state reachable from the start satisfies c2
            budget.spend()
            best_g[c2] = g2
            parent[c2] = (c, k)
            counter += 1
            tie = -g2 if cheapest else 0.0  # A*: among equal estimates, nearest the start first
            heapq.heappush(queue, (g2 + weight * h, tie, counter, c2, g2))
    if start is not None:
        return Regression(goal, (), goal.holds(start), len(order), True)
    steps = tuple(Step(Condition(*c), parent[c][1], Condition(*parent[c][0]), best_g[c])
                  for c in order if c != root)
    return Regression(goal, steps, False, len(order), True)


def _chain(goal: Condition, last: _Key, parent: dict[_Key, tuple[_Key, int]],
           best_g: dict[_Key, float], expanded: int) -> Regression:
    steps: list[Step] = []
    c, root = last, (goal.pos, goal.neg)
    while c != root:
        up, k = parent[c]
        steps.append(Step(Condition(*c), k, Condition(*up), best_g[c]))
        c = up
    return Regression(goal, tuple(reversed(steps)), True, expanded, False)


def goal_condition(task: GroundTask) -> Condition:
    return Condition(task.goal_pos, task.goal_neg)


def first_step(steps: tuple[Step, ...], state: int) -> Step | None:
    """The step the regression tree runs in `state` (the leftmost whose condition holds)."""
    for step in steps:
        if step.condition.holds(state):
            return step
    return None


def step_node(task: GroundTask, step: Step, failures: str) -> Node:
    lits = step.condition.lits()
    act = action_node(task, step.skill, failures)
    children = [conjunction_node(task, (lit,)) for lit in lits] + [act]
    name = f"{task.skills[step.skill].name} when {conjunction_text(task, lits)}"
    leads_to = conjunction_text(task, step.leads_to.lits())
    return build.reactive_sequence(children, name=name, meta=(("_leads_to", leads_to),))


def tree(task: GroundTask, goal: Condition, steps: tuple[Step, ...], failures: str,
         what: str = "goal") -> Node:
    """The regression tree: goal check first, then the steps, SUCCESS only at the goal."""
    goal_lits = goal.lits()
    check = conjunction_node(task, goal_lits, name=f"{what} holds")
    if not steps:
        return check
    chain = build.reactive_fallback([step_node(task, s, failures) for s in steps],
                                    name=f"a step towards the {what}")
    keep = control("KeepRunningUntilFailure", chain, name=f"keep stepping until the {what}")
    return build.reactive_fallback([check, keep], name=f"reach {conjunction_text(task, goal_lits)}",
                                   meta=(("_method", "regression"),))
