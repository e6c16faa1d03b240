"""Backward chaining: PPA trees that are sound, complete and compact.

`synthesize(task)` works in three stages:

1. Proofs of unreachability first: a goal atom that the delete relaxation cannot reach, or a
   goal that needs an h2-mutex pair, is unreachable from the initial state (NoTreeError).
2. Atom-level backward chaining, PA-BT style (Colledanchise & Ögren): start from the goal
   literals, explore every world state the tree can reach (ticks with every outcome the
   failure regime allows, and disturbances), and fix the first problem found: a condition
   that fails is replaced by its PPA (all achieving ground skills, cheapest first, each
   `ReactiveSequence(preconditions..., action)`); an action that undoes a literal achieved
   to its left is a conflict, resolved by raising the priority of the subtree that ran it
   (moving it left of the literal). Repeat until every recoverable reachable state leads to
   the goal.
3. When chaining cannot resolve a conflict (the Sussman anomaly), loops, or with
   `complete=True`, conjunction-level regression (BT Expansion / OBTEA, `regression.py`)
   gives the tree; an exhausted regression proves the goal unreachable.

Contingencies go to the left of the mission (`contingency.py`), their recoveries built by
complete regression; the closed-loop exploration includes them.
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass
from functools import partial

from btsynth.bt.nodes import depth, size
from btsynth.errors import InputError, LimitReached, NoTreeError
from btsynth.synth.backchain import ppa_tree, regression
from btsynth.synth.backchain.contingency import (
    Policy,
    Recovery,
    plan_recoveries,
    recovery_builder,
    with_contingencies,
    with_recoveries,
)
from btsynth.synth.backchain.literals import (
    FAILURE_REGIMES,
    GLit,
    achievers,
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
    mutexes,
    relaxed_costs,
)
from btsynth.synth.result import Synthesis
from btsynth.task.ground import GroundTask

DEFAULT_MAX_NODES = 500_000
RECOVERABILITY_STATES = 20_000  # exact search size for deciding that a state is unrecoverable
DISTURBANCE_REGIMES = ("none", "declared")
UNREACHABLE = "goal unreachable from the initial state (proven)"


@dataclass(frozen=True)
class Regime:
    """What the tree must withstand: failures none|declared|any, disturbances none|declared."""

    failures: str = "declared"
    disturbances: str = "declared"


@dataclass(frozen=True)
class Violation:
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

    def __init__(self, task: GroundTask, budget: Budget):
        self.task = task
        self.budget = budget
        self.known: dict[int, bool] = {}

    def __call__(self, state: int) -> bool:
        if state not in self.known:
            self.known[state] = self._decide(state)
        return self.known[state]

    def _decide(self, state: int) -> bool:
        costs = relaxed_costs(self.task, state)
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
        if regime.failures != "none":
            out.extend(f.apply(state) for f in skill.failures)
    if regime.disturbances == "declared":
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


def _alternatives(task: GroundTask, failed: Failed, mutex: Mutexes,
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
    costs = relaxed_costs(task, state) if state is not None else None
    ranked = []
    for k in achievers(task, failed.lit):
        skill = task.skills[k]
        pres = skill_preconditions(task, skill)
        if any(p in blocked for p in pres) or not mutex.consistent(skill.pre_pos, skill.pre_neg):
            continue
        estimate = skill.cost + (conjunction_cost(costs, skill.pre_pos) if costs else 0.0)
        ranked.append(((estimate, skill.cost, k), Alt(k, tuple(Cond(p) for p in pres))))
    ranked.sort(key=lambda item: item[0])
    return tuple(alt for _, alt in ranked)


def chain_atoms(task: GroundTask, regime: Regime, budget: Budget, mutex: Mutexes,
                recoveries: tuple[Recovery, ...], recoverable: _Recoverability) -> Mission:
    """PA-BT: grow the mission until the closed loop has no problem left."""
    mission: Mission = tuple(Cond(lit) for lit in _goal_literals(task))
    tried = {mission}

    def expandable(failed: tuple[Failed, ...]) -> bool:
        return any(_alternatives(task, f, mutex) for f in failed)

    while True:
        policy = with_recoveries(recoveries, partial(ppa_tree.tick, mission))
        violation = explore(task, policy, regime, budget, recoverable, expandable)
        if violation is None:
            return mission
        mission = _fix(task, mission, violation, mutex)
        if mission in tried:
            raise _Stuck("raising priority went round in a circle")
        tried.add(mission)
        budget.spend(ppa_tree.size(mission))


def _most_promising(task: GroundTask, mission: Mission, violation: Violation,
                    mutex: Mutexes) -> tuple[Failed, tuple[Alt, ...]] | None:
    """The failed condition to expand: the one whose enclosing alternatives look cheapest to
    run from the failing state (sum of skill cost plus h_add of the preconditions), first in
    tick order on ties. Expanding the first failure alone (plain PA-BT) may chase a
    precondition of an alternative that cannot run anyway."""
    costs = relaxed_costs(task, violation.state)
    best = None
    for order, failed in enumerate(violation.tick.failed):
        alternatives = _alternatives(task, failed, mutex, violation.state)
        if not alternatives:
            continue
        score = sum(task.skills[alt.skill].cost
                    + conjunction_cost(costs, task.skills[alt.skill].pre_pos)
                    for alt in ppa_tree.enclosing_alts(mission, failed.path))
        key = (score, order)
        if best is None or key < best[0]:
            best = (key, failed, alternatives)
    return None if best is None else (best[1], best[2])


def _fix(task: GroundTask, mission: Mission, violation: Violation, mutex: Mutexes) -> Mission:
    if violation.kind == "conflict":
        assert violation.guard is not None
        return ppa_tree.raise_priority(mission, violation.guard)
    if violation.kind == "failure":
        choice = _most_promising(task, mission, violation, mutex)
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


def _by_regression(task: GroundTask, regime: Regime, budget: Budget, mutex: Mutexes,
                   recoveries: tuple[Recovery, ...], recoverable: _Recoverability,
                   complete: bool) -> tuple[tuple[regression.Step, ...], bool, bool]:
    """Regression steps: the chain from the initial state when it withstands the regime, else
    every step (complete). Returns the steps, whether they are complete, whether they withstand
    the regime."""
    goal = regression.goal_condition(task)
    if not complete:
        chain = regression.search(task, goal, mutex, budget, start=task.initial)
        if not chain.covers_start:
            raise NoTreeError(f"{UNREACHABLE}: regression from the goal exhausted "
                              f"{chain.expanded} conditions without reaching the initial state")
        policy = with_recoveries(recoveries, _regression_policy(chain.steps, goal))
        if explore(task, policy, regime, budget, recoverable) is None:
            return chain.steps, False, True
    full = regression.search(task, goal, mutex, budget)
    if not goal.holds(task.initial) and regression.first_step(full.steps, task.initial) is None:
        raise NoTreeError(f"{UNREACHABLE}: regression from the goal exhausted "
                          f"{full.expanded} conditions without reaching the initial state")
    policy = with_recoveries(recoveries, _regression_policy(full.steps, goal))
    return full.steps, True, explore(task, policy, regime, budget, recoverable) is None


# ---------------------------------------------------------------- entry point

def _prove_reachable(task: GroundTask, mutex: Mutexes) -> None:
    if task.goal_impossible:
        raise NoTreeError(f"{UNREACHABLE}: the goal needs a static atom with the other value")
    costs = relaxed_costs(task, task.initial)
    missing = [i for i in range(len(task.atoms)) if task.goal_pos >> i & 1 and costs[i] == INF]
    if missing:
        names = ", ".join(str(task.atoms[i]) for i in missing)
        raise NoTreeError(f"{UNREACHABLE}: no sequence of skills can make {names} true, "
                          "even ignoring delete effects")
    if not mutex.consistent(task.goal_pos, task.goal_neg):
        raise NoTreeError(f"{UNREACHABLE}: the goal literals are never true together "
                          "in any reachable state (an h2 mutex: two atoms that no "
                          "reachable state holds together)")


def _check_regime(regime: Regime) -> None:
    if regime.failures not in FAILURE_REGIMES:
        raise InputError(f"failures must be one of {', '.join(FAILURE_REGIMES)}, "
                         f"found {regime.failures!r}")
    if regime.disturbances not in DISTURBANCE_REGIMES:
        raise InputError(f"disturbances must be one of {', '.join(DISTURBANCE_REGIMES)}, "
                         f"found {regime.disturbances!r}")


def synthesize(task: GroundTask, *, complete: bool = False, max_nodes: int = DEFAULT_MAX_NODES,
               timeout: float | None = None, failures: str | None = None,
               disturbances: str | None = None) -> Synthesis:
    """A backward-chained tree that reaches the goal from the initial state.

    The tree withstands the failure regime and the disturbances asked for whenever chaining
    can make it so (details say `robust` yes/no); it always converges from the initial state
    without failures or disturbances. `complete=True` gives the conjunction-level tree that
    converges from every reachable state the goal can be reached from.

    Raises NoTreeError when the goal is proven unreachable from the initial state, and
    LimitReached when `max_nodes` search nodes or `timeout` seconds run out first.
    `failures` / `disturbances` default to the spec's `verify:` block, else "declared".
    """
    started = time.perf_counter()
    asked = task.spec.verify
    failures = failures or (asked.failures if asked else "declared")
    disturbances = disturbances or (asked.disturbances if asked else "declared")
    regime = Regime(failures, disturbances)
    _check_regime(regime)
    budget = Budget(max_nodes, timeout)
    mutex = mutexes(task)
    _prove_reachable(task, mutex)
    recoveries = plan_recoveries(task, mutex, budget)
    recoverable = _Recoverability(task, budget)
    notes: list[tuple[str, str]] = []
    mission_node, how, robust = None, "", False
    if not complete:
        try:
            mission = chain_atoms(task, regime, budget, mutex, recoveries, recoverable)
            mission_node, how, robust = ppa_tree.to_node(task, mission, failures), "ppa", True
        except _Stuck as stuck:
            notes.append(("atom_level", f"gave up: {stuck}"))
    if mission_node is None:
        steps, is_complete, robust = _by_regression(task, regime, budget, mutex, recoveries,
                                                    recoverable, complete)
        mission_node = regression.tree(task, regression.goal_condition(task), steps, failures)
        how = ("regression (complete)" if is_complete
               else "regression (chain from the initial state)")
        notes.append(("regression_steps", str(len(steps))))
    tree = with_contingencies(task, task.spec, mission_node,
                              recovery_builder(task, recoveries, failures))
    details = (("tree", how), ("robust", "yes" if robust else "no"),
               ("failures", failures), ("disturbances", disturbances),
               ("nodes", str(size(tree))), ("depth", str(depth(tree)))) + tuple(notes)
    return Synthesis("backchain", tree, time.perf_counter() - started, details)
