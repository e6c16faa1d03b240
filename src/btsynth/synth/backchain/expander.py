"""Backward chaining: PPA trees that are sound, complete and compact.

`synthesize(task)` works in four stages:

1. Proofs of unreachability first: a goal atom that the delete relaxation cannot reach, or a
   goal that needs an h2-mutex pair, is unreachable from the initial state (NoTreeError).
2. Atom-level backward chaining, PA-BT style (Colledanchise & Ögren): start from the goal
   literals, explore every world state the tree can reach (ticks with every outcome the
   failure regime allows, and disturbances), and fix the first problem found: a condition
   that fails is replaced by its PPA (all achieving ground skills, cheapest first, each
   `ReactiveSequence(preconditions..., action)`); an action that undoes a literal achieved
   to its left is a conflict, resolved by raising the priority of the subtree that ran it
   (moving it left of the literal). Repeat until every recoverable reachable state leads to
   the goal. Tried on worlds of at most ATOM_LEVEL_SKILLS ground skills.
3. Cost: the cheapest regression chain from the initial state (A* with the FF estimate,
   over the skills the goal needs, `relevance.py`). A PPA tree whose good-weather run costs
   more is replaced by that chain when the chain withstands the regime too; on larger worlds
   the chain is the tree.
4. When chaining cannot resolve a conflict (the Sussman anomaly), loops, or with
   `complete=True`, conjunction-level regression (BT Expansion / OBTEA, `regression.py`)
   gives the tree; an exhausted regression proves the goal unreachable.

What does not depend on the goal (h2 mutexes, the skill index, relaxed costs and relaxed
plans from the initial state) lives in a `WorldAnalysis` (`analysis.py`), computed on first
use and passed to later calls for other goals of the same world.

Contingencies go to the left of the mission (`contingency.py`), their recoveries built by
complete regression; the closed-loop exploration includes them.
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Callable
from functools import partial
from typing import NamedTuple

from btsynth.bt.nodes import depth, size
from btsynth.common import Disturbances, Failures
from btsynth.errors import InputError, LimitReached, NoTreeError
from btsynth.limits import MAX_SEARCH_NODES
from btsynth.synth.backchain import ppa_tree, regression
from btsynth.synth.backchain.analysis import WorldAnalysis, analysis_for
from btsynth.synth.backchain.contingency import (
    Policy,
    Recovery,
    plan_recoveries,
    recovery_builder,
    with_contingencies,
    with_recoveries,
)
from btsynth.synth.backchain.literals import (
    GLit,
    lit_holds,
    skill_preconditions,
)
from btsynth.synth.backchain.ppa_tree import (
    ACT,
    FAILURE,
    SUCCESS,
    Alt,
    Cond,
    Failed,
    Guard,
    Mission,
    Ppa,
    Tick,
)
from btsynth.synth.backchain.reachability import (
    INF,
    Budget,
    Mutexes,
    conjunction_cost,
    goal_reachable,
)
from btsynth.synth.backchain.relevance import relevant_skills
from btsynth.synth.result import Synthesis
from btsynth.task.ground import GroundTask
from btsynth.task.regime import DISTURBANCES, FAILURES, Regime

RECOVERABILITY_STATES = 20_000  # exact search size for deciding that a state is unrecoverable
UNREACHABLE = "goal unreachable from the initial state (proven)"
# Atom-level chaining ranks alternatives by a delete relaxation over every ground skill in
# each state it expands; above this many ground skills it is not tried.
ATOM_LEVEL_SKILLS = 1000
# Search nodes for the cheapest chain (A* without a weight can need far more than the weighted
# search): few where atom-level chaining is tried (the chain only checks the PPA tree's cost),
# many where the chain is the tree.
CHEAPEST_CHAIN_NODES = {"with atom level": 5_000, "chain only": 50_000}


class Violation(NamedTuple):
    kind: str  # "failure" | "conflict" | "livelock"
    state: int
    tick: Tick
    guard: Guard | None = None


class _Stuck(Exception):
    """Atom-level chaining cannot make the tree work (a conflict it cannot resolve, a loop)."""


class _Recoverability:
    """Whether the tree is to blame for a world state: False only when the goal is proven
    unreachable from it (relaxed reachability, or an exact search of at most
    RECOVERABILITY_STATES states). A state it cannot decide counts as recoverable, so the
    tree is never excused without proof. Answers are remembered."""

    def __init__(self, task: GroundTask, budget: Budget, analysis: WorldAnalysis):
        self.task = task
        self.budget = budget
        self.analysis = analysis
        self.known: dict[int, bool] = {}

    def __call__(self, state: int) -> bool:
        if state not in self.known:
            self.known[state] = self._decide(state)
        return self.known[state]

    def _decide(self, state: int) -> bool:
        costs = self.analysis.costs_from(state)
        if any(costs[i] == INF for i in range(len(self.task.atoms)) if self.task.goal_pos >> i & 1):
            return False
        search = Budget(RECOVERABILITY_STATES, self.budget.timeout)
        try:
            return goal_reachable(self.task, state, search)
        except LimitReached:
            return True
        finally:
            self.budget.spend(search.spent)


# ---------------------------------------------------------------- closed-loop exploration

def _successors(task: GroundTask, state: int, decision: Tick, regime: Regime) -> list[int]:
    out = []
    if decision.status == ACT:
        skill = task.skills[decision.skill]
        out.append(skill.apply(state))
        if regime.failures != Failures.NONE:
            out.extend(f.apply(state) for f in skill.failures)
    if regime.disturbances == Disturbances.DECLARED:
        out.extend(d.apply(state) for d in task.disturbances if d.applicable(state))
    return out


def _innermost(broken: list[Guard]) -> Guard:
    return min(broken, key=lambda g: (-len(g.seq), g.left))


def explore(task: GroundTask, policy: Policy, regime: Regime, budget: Budget,
            recoverable: _Recoverability, expandable=None) -> Violation | None:
    """The first problem of the closed loop, in breadth-first order from the initial state.

    A FAILURE is a problem in a recoverable state (or whenever `expandable` says one of the
    failed conditions can be expanded); an action that breaks a guard is a conflict; a state
    whose success path never reaches the goal is a livelock (when recoverable).
    """
    order: list[int] = []
    decisions: dict[int, Tick] = {}
    queue = deque([task.initial])
    seen = {task.initial}
    while queue:
        state = queue.popleft()
        budget.spend()
        decision = policy(state)
        decisions[state] = decision
        order.append(state)
        if decision.status == SUCCESS:
            continue
        if decision.status == FAILURE:
            if expandable is not None and expandable(decision.failed):
                return Violation("failure", state, decision)
            if recoverable(state):
                return Violation("failure", state, decision)
            continue
        after = task.skills[decision.skill].apply(state)
        broken = [g for g in decision.guards if not lit_holds(g.lit, after)]
        if broken:
            return Violation("conflict", state, decision, _innermost(broken))
        for nxt in _successors(task, state, decision, regime):
            if nxt not in seen:
                seen.add(nxt)
                queue.append(nxt)
    return _livelock(task, order, decisions, recoverable)


def _livelock(task: GroundTask, order: list[int], decisions: dict[int, Tick],
              recoverable: _Recoverability) -> Violation | None:
    good: dict[int, bool] = {}
    for start in order:
        path: list[int] = []
        on_path: set[int] = set()
        state = start
        while state not in good:
            decision = decisions[state]
            if decision.status != ACT:
                good[state] = decision.status == SUCCESS
                break
            if state in on_path:
                break  # a cycle of successful actions that never reaches the goal
            path.append(state)
            on_path.add(state)
            state = task.skills[decision.skill].apply(state)
        verdict = good.get(state, False)
        for s in path:
            good[s] = verdict
    for state in order:
        if not good[state] and decisions[state].status == ACT and recoverable(state):
            return Violation("livelock", state, decisions[state])
    return None


# ---------------------------------------------------------------- atom-level chaining (PA-BT)

def _goal_literals(task: GroundTask) -> tuple[GLit, ...]:
    """The fluent goal literals, in the order the spec writes the goal."""
    out: list[GLit] = []
    for lit in task.spec.goal:
        index = task.index.get(lit.atom)
        if index is not None and (index, lit.positive) not in out:
            out.append((index, lit.positive))
    for index in range(len(task.atoms)):  # anything grounding put in the goal masks besides
        for positive, mask in ((True, task.goal_pos), (False, task.goal_neg)):
            if mask >> index & 1 and (index, positive) not in out:
                out.append((index, positive))
    return tuple(out)


def _alternatives(task: GroundTask, failed: Failed, mutex: Mutexes, analysis: WorldAnalysis,
                  state: int | None = None) -> tuple[Alt, ...]:
    """The PPA alternatives for a failed condition, most promising first.

    Pruned: alternatives that can never run, because a precondition is an ancestor's literal
    (false whenever this PPA is ticked) or no reachable state satisfies the preconditions.
    Order: estimated cost from `state` (the skill's cost plus the h_add cost of its
    preconditions from the state the condition failed in), then the skill's cost, then task
    order. Alternatives the relaxation cannot reach from there come last, but stay: a
    disturbance may make them the right choice.
    """
    blocked = set(failed.ancestors) | {failed.lit}
    costs = analysis.costs_from(state) if state is not None else None
    ranked = []
    found = analysis.achievers_of(*failed.lit)
    for k in sorted(found, key=lambda k: (task.skills[k].cost, k)):
        skill = task.skills[k]
        pres = skill_preconditions(task, skill)
        if any(p in blocked for p in pres) or not mutex.consistent(skill.pre_pos, skill.pre_neg):
            continue
        estimate = skill.cost + (conjunction_cost(costs, skill.pre_pos) if costs else 0.0)
        ranked.append(((estimate, skill.cost, k), Alt(k, tuple(Cond(p) for p in pres))))
    ranked.sort(key=lambda item: item[0])
    return tuple(alt for _, alt in ranked)


def chain_atoms(task: GroundTask, regime: Regime, budget: Budget, mutex: Mutexes,
                recoveries: tuple[Recovery, ...], recoverable: _Recoverability,
                analysis: WorldAnalysis) -> Mission:
    """PA-BT: grow the mission until the closed loop has no problem left."""
    mission: Mission = tuple(Cond(lit) for lit in _goal_literals(task))
    tried = {mission}

    def expandable(failed: tuple[Failed, ...]) -> bool:
        return any(_alternatives(task, f, mutex, analysis) for f in failed)

    while True:
        policy = with_recoveries(recoveries, partial(ppa_tree.tick, mission))
        violation = explore(task, policy, regime, budget, recoverable, expandable)
        if violation is None:
            return mission
        mission = _fix(task, mission, violation, mutex, analysis)
        if mission in tried:
            raise _Stuck("raising priority went round in a circle")
        tried.add(mission)
        budget.spend(ppa_tree.size(mission))


def _most_promising(task: GroundTask, mission: Mission, violation: Violation, mutex: Mutexes,
                    analysis: WorldAnalysis) -> tuple[Failed, tuple[Alt, ...]] | None:
    """The failed condition to expand: the one whose enclosing alternatives look cheapest to
    run from the failing state (sum of skill cost plus h_add of the preconditions), first in
    tick order on ties. Expanding the first failure alone (plain PA-BT) may chase a
    precondition of an alternative that cannot run anyway."""
    costs = analysis.costs_from(violation.state)
    best = None
    for order, failed in enumerate(violation.tick.failed):
        alternatives = _alternatives(task, failed, mutex, analysis, violation.state)
        if not alternatives:
            continue
        score = sum(task.skills[alt.skill].cost
                    + conjunction_cost(costs, task.skills[alt.skill].pre_pos)
                    for alt in ppa_tree.enclosing_alts(mission, failed.path))
        key = (score, order)
        if best is None or key < best[0]:
            best = (key, failed, alternatives)
    return None if best is None else (best[1], best[2])


def _fix(task: GroundTask, mission: Mission, violation: Violation, mutex: Mutexes,
         analysis: WorldAnalysis) -> Mission:
    if violation.kind == "conflict":
        assert violation.guard is not None
        return ppa_tree.raise_priority(mission, violation.guard)
    if violation.kind == "failure":
        choice = _most_promising(task, mission, violation, mutex, analysis)
        if choice is not None:
            failed, alternatives = choice
            expanded = ppa_tree.replace(mission, failed.path, Ppa(failed.lit, alternatives))
            return ppa_tree.checks_first(expanded, failed.path[:-1])
        raise _Stuck(f"no condition to expand in {task.describe(violation.state)}")
    raise _Stuck(f"the tree loops without reaching the goal from {task.describe(violation.state)}")


# ---------------------------------------------------------------- regression fallback

def _regression_policy(steps: tuple[regression.Step, ...], goal: regression.Condition) -> Policy:
    def decide(state: int) -> Tick:
        if goal.holds(state):
            return Tick(SUCCESS)
        step = regression.first_step(steps, state)
        return Tick(FAILURE) if step is None else Tick(ACT, step.skill)
    return decide


def cheapest_chain(task: GroundTask, mutex: Callable[[], Mutexes], budget: Budget,
                   analysis: WorldAnalysis) -> regression.Regression | None:
    """The cheapest regression chain from the initial state (A*, FF estimate): first over the
    skills relevant to the goal (`relevance.py`), pruned by the h2 pairs of those skills
    alone, then, when they do not reach the initial state, over every skill, pruned by
    `mutex()` (the world's, asked for only then). Which sound mutexes prune does not change
    the chain found: a condition they reject holds in no state the chain's skills reach from
    the initial state, and neither does any condition regressed from it, so it is never on a
    chain, never subsumes one on a chain, and never gives one its cost. Its `covers_start` is
    False only when the goal is unreachable. None when CHEAPEST_CHAIN_NODES search nodes do
    not suffice; the nodes spent count against `budget`."""
    goal = regression.goal_condition(task)
    role = "with atom level" if len(task.skills) <= ATOM_LEVEL_SKILLS else "chain only"
    own = Budget(CHEAPEST_CHAIN_NODES[role], budget.timeout)
    try:
        relevant = relevant_skills(task, analysis)
        if len(relevant) < len(task.skills):
            found = regression.search(task, goal, analysis.chain_mutexes(relevant), own,
                                      start=task.initial, analysis=analysis, cheapest=True,
                                      skills=relevant)
            if found.covers_start:
                return found
        return regression.search(task, goal, mutex(), own, start=task.initial,
                                 analysis=analysis, cheapest=True)
    except LimitReached:
        if own.spent <= own.max_nodes:
            raise  # the timeout, not the node count: the caller's limit
        return None
    finally:
        budget.spend(min(own.spent, own.max_nodes))


def chain_cost(task: GroundTask, steps: tuple[regression.Step, ...]) -> float:
    return sum(task.skills[step.skill].cost for step in steps)


def nominal_cost(task: GroundTask, policy: Policy) -> float:
    """The cost of the skills the tree runs from the initial state when every skill succeeds
    and nothing disturbs it; infinite when that run does not end in SUCCESS."""
    state, total, seen = task.initial, 0.0, set()
    while state not in seen:
        seen.add(state)
        decision = policy(state)
        if decision.status != ACT:
            return total if decision.status == SUCCESS else INF
        total += task.skills[decision.skill].cost
        state = task.skills[decision.skill].apply(state)
    return INF


def _by_regression(task: GroundTask, regime: Regime, budget: Budget,
                   mutex: Callable[[], Mutexes], recoveries: tuple[Recovery, ...],
                   recoverable: _Recoverability, chain: regression.Regression | None,
                   complete: bool) -> tuple[tuple[regression.Step, ...], bool, bool]:
    """Regression steps: the cheapest chain from the initial state when it withstands the
    regime, else every step (complete). Returns the steps, whether they are complete, whether
    they withstand the regime. `mutex()`: the world's h2 pairs, asked for only when the chain
    does not do."""
    goal = regression.goal_condition(task)
    if chain is not None:
        policy = with_recoveries(recoveries, _regression_policy(chain.steps, goal))
        if explore(task, policy, regime, budget, recoverable) is None:
            return chain.steps, False, True
    elif not complete:  # no cheapest chain within its node limit: the weighted search's
        found = regression.search(task, goal, mutex(), budget, start=task.initial)
        if not found.covers_start:
            raise NoTreeError(f"{UNREACHABLE}: regression from the goal exhausted "
                              f"{found.expanded} conditions without reaching the initial state")
        policy = with_recoveries(recoveries, _regression_policy(found.steps, goal))
        if explore(task, policy, regime, budget, recoverable) is None:
            return found.steps, False, True
    full = regression.search(task, goal, mutex(), budget)
    if not goal.holds(task.initial) and regression.first_step(full.steps, task.initial) is None:
        raise NoTreeError(f"{UNREACHABLE}: regression from the goal exhausted "
                          f"{full.expanded} conditions without reaching the initial state")
    policy = with_recoveries(recoveries, _regression_policy(full.steps, goal))
    return full.steps, True, explore(task, policy, regime, budget, recoverable) is None


# ---------------------------------------------------------------- entry point

def _prove_relaxed_reachable(task: GroundTask, analysis: WorldAnalysis) -> None:
    if task.goal_impossible:
        raise NoTreeError(f"{UNREACHABLE}: the goal needs a static atom with the other value")
    costs = analysis.costs_from(task.initial)
    missing = [i for i in range(len(task.atoms)) if task.goal_pos >> i & 1 and costs[i] == INF]
    if missing:
        names = ", ".join(str(task.atoms[i]) for i in missing)
        raise NoTreeError(f"{UNREACHABLE}: no sequence of skills can make {names} true, "
                          "even ignoring delete effects")


def _world_mutexes(task: GroundTask, analysis: WorldAnalysis) -> Mutexes:
    """The world's h2 pairs, once the goal is proven not to need one of them."""
    mutex = analysis.mutexes
    if not mutex.consistent(task.goal_pos, task.goal_neg):
        raise NoTreeError(f"{UNREACHABLE}: the goal literals are never true together "
                          "in any reachable state (an h2 mutex: two atoms that no "
                          "reachable state holds together)")
    return mutex


def _check_regime(failures: str, disturbances: str) -> None:
    if failures not in FAILURES:
        raise InputError(f"failures must be one of {', '.join(FAILURES)}, found {failures!r}")
    if disturbances not in DISTURBANCES:
        raise InputError(f"disturbances must be one of {', '.join(DISTURBANCES)}, "
                         f"found {disturbances!r}")


def synthesize(task: GroundTask, *, complete: bool = False, max_nodes: int = MAX_SEARCH_NODES,
               timeout: float | None = None, failures: str | None = None,
               disturbances: str | None = None,
               analysis: WorldAnalysis | None = None) -> Synthesis:
    """A backward-chained tree that reaches the goal from the initial state.

    The tree withstands the failure regime and the disturbances asked for whenever chaining
    can make it so (details say `robust` yes/no); it always converges from the initial state
    without failures or disturbances, and its run from there costs no more than the cheapest
    regression chain's whenever that chain withstands the regime (details: `nominal_cost`).
    Atom-level chaining (PPA trees) is tried on worlds of at most ATOM_LEVEL_SKILLS ground
    skills, and kept when its run is that cheap; otherwise the cheapest regression chain is
    the tree when it withstands the regime. `complete=True` gives the conjunction-level tree
    that converges from every reachable state the goal can be reached from.

    `analysis`: what is known about the task's world from an earlier call (another goal of
    the same domain); it is extended, never recomputed.

    Raises NoTreeError when the goal is proven unreachable from the initial state, and
    LimitReached when `max_nodes` search nodes or `timeout` seconds run out first.
    `failures` / `disturbances` default to the spec's `verify:` block, else "declared".
    """
    started = time.perf_counter()
    asked = task.spec.verify
    failures = failures or (asked.failures if asked else Failures.DECLARED)
    disturbances = disturbances or (asked.disturbances if asked else Disturbances.DECLARED)
    _check_regime(failures, disturbances)
    regime = Regime(failures=failures, disturbances=disturbances)  # what the tree withstands
    budget = Budget(max_nodes, timeout)
    world = analysis_for(task, analysis)
    _prove_relaxed_reachable(task, world)
    mutex = partial(_world_mutexes, task, world)  # asked for by what needs it, not before
    small = len(task.skills) <= ATOM_LEVEL_SKILLS
    if small or complete or task.contingencies:
        mutex()  # atom-level chaining, complete regression and recoveries prune with it
    recoveries = plan_recoveries(task, mutex(), budget) if task.contingencies else ()
    recoverable = _Recoverability(task, budget, world)
    notes: list[tuple[str, str]] = []
    mission_node, how, robust = None, "", False
    chain: regression.Regression | None = None
    costs: tuple[tuple[str, str], ...] = ()
    if not complete:
        if small:
            try:
                mission = chain_atoms(task, regime, budget, mutex(), recoveries, recoverable,
                                      world)
                policy = with_recoveries(recoveries, _ppa_policy(mission))
                nominal = nominal_cost(task, policy)
                chain = cheapest_chain(task, mutex, budget, world)
                cheaper = chain is not None and chain.covers_start and \
                    chain_cost(task, chain.steps) < nominal and \
                    _withstands(task, regime, budget, recoverable, recoveries, chain)
                if not cheaper:
                    mission_node, how, robust = ppa_tree.to_node(task, mission, failures), \
                        "ppa", True
                    costs = (("nominal_cost", f"{nominal:g}"),)
                else:
                    assert chain is not None
                    notes.append(("atom_level", f"its run costs {nominal:g}, more than the "
                                  f"cheapest chain's {chain_cost(task, chain.steps):g}"))
            except _Stuck as stuck:
                notes.append(("atom_level", f"gave up: {stuck}"))
        else:
            notes.append(("atom_level", f"not tried: more than {ATOM_LEVEL_SKILLS} ground "
                                        "skills"))
        if mission_node is None and chain is None:
            chain = cheapest_chain(task, mutex, budget, world)
        if chain is not None and not chain.covers_start:
            raise NoTreeError(f"{UNREACHABLE}: regression from the goal exhausted "
                              f"{chain.expanded} conditions without reaching the initial state")
    if mission_node is None:
        steps, is_complete, robust = _by_regression(task, regime, budget, mutex, recoveries,
                                                    recoverable, chain, complete)
        mission_node = regression.tree(task, regression.goal_condition(task), steps, failures)
        how = "regression (complete)" if is_complete \
            else "regression (chain from the initial state)"
        notes.append(("regression_steps", str(len(steps))))
        if not is_complete:
            costs = (("nominal_cost", f"{chain_cost(task, steps):g}"),)
    tree = with_contingencies(task, task.spec, mission_node,
                              recovery_builder(task, recoveries, failures))
    details = (("tree", how), ("robust", "yes" if robust else "no"),
               ("failures", failures), ("disturbances", disturbances),
               ("nodes", str(size(tree))), ("depth", str(depth(tree)))) + costs + tuple(notes)
    return Synthesis("backchain", tree, time.perf_counter() - started, details)


def _ppa_policy(mission: Mission) -> Policy:
    def decide(state: int) -> Tick:
        return ppa_tree.tick(mission, state)
    return decide


def _withstands(task: GroundTask, regime: Regime, budget: Budget, recoverable: _Recoverability,
                recoveries: tuple[Recovery, ...], chain: regression.Regression) -> bool:
    goal = regression.goal_condition(task)
    policy = with_recoveries(recoveries, _regression_policy(chain.steps, goal))
    return explore(task, policy, regime, budget, recoverable) is None
