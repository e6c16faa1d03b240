"""The planner method (docs/design.md §4.2): a tree from unified-planning plans.

1. one plan from the initial state to the goal, from a unified-planning engine;
2. shaped as an RLDC (default), a plain Sequence (the good-weather baseline, no contingencies)
   or a parallel RLDC (`registry.SHAPES`);
3. `complete=True` (RLDC only): the mission also gets a plan from every world state reachable
   with the domain's skills, declared failures and disturbances that no step covers yet, all
   chained into one RLDC (see `rldc.merge_chains`); states from which the planner proves the
   goal unreachable are skipped and counted;
4. contingencies (RLDC and parallel shapes) go to the left of the mission. The recovery of a
   contingency is itself a chained RLDC of planner plans to its `achieve` condition, one plan
   for every state where it triggers that no step covers yet: the states of the plan's run
   and those one disturbance away from them (`neighbourhood`), or with `complete` every
   reachable state. With the RLDC shape the mission is then also planned from the state each
   recovery ends in, so the mission continues after a recovery.

Robust synthesis (`btsynth.synth.robust.planner`) starts from the same parts (`first_round`)
and grows them.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from btsynth import registry
from btsynth.bt.nodes import Node
from btsynth.common import Failures
from btsynth.domain.model import Literal
from btsynth.errors import InputError, LimitReached, NoTreeError, ToolError
from btsynth.limits import MAX_COVERED_STATES
from btsynth.synth.backchain.contingency import with_contingencies
from btsynth.synth.planner import rldc
from btsynth.synth.planner import up_planner as planners
from btsynth.synth.request import Request
from btsynth.synth.result import Synthesis
from btsynth.task.ground import GroundTask
from btsynth.task.statespace import recoverable, state_space


@dataclass(frozen=True)
class Deadline:
    """The time left for planner calls (None: unlimited)."""

    end: float | None

    @staticmethod
    def after(seconds: float | None) -> Deadline:
        return Deadline(None if seconds is None else time.monotonic() + seconds)

    def left(self, engine: str) -> float | None:
        if self.end is None:
            return None
        remaining = self.end - time.monotonic()
        if remaining <= 0:
            raise ToolError(f"planner {engine} timed out: the `timeout` budget is spent")
        return remaining

    def passed(self) -> bool:
        return self.end is not None and time.monotonic() >= self.end


def plan_within(task: GroundTask, engine: str, deadline: Deadline, start: int | None = None,
                goal: tuple[Literal, ...] | None = None) -> planners.Plan:
    """One planner call in what is left of the deadline; the engine is stopped at the
    deadline (no grace: the budget ends there). When the call times out because the
    deadline passed, the message says that the whole synthesis' budget ran out (not only
    the planner's own time)."""
    left = deadline.left(engine)
    try:
        return planners.plan(task, engine=engine, start=start, goal=goal, timeout=left,
                             grace=0.0)
    except ToolError as error:
        if left is not None and deadline.passed():
            raise ToolError(f"planner {engine} timed out: the `timeout` budget of the "
                            f"synthesis ran out during this call ({left:.3g} s of it were "
                            "left)") from error
        raise


@dataclass(frozen=True)
class Covering:
    """Plans chained into one RLDC, and what covering them took."""

    plans: tuple[tuple, ...]  # each a tuple of GroundSkill
    planner_calls: int
    unrecoverable: int  # states the planner proved cannot reach the target


Recoveries = dict[str, tuple[Covering, tuple[int, ...]]]  # contingency -> plans, their starts


# -- reachable states --------------------------------------------------------------------------

def covered_states(task: GroundTask, deadline: Deadline = Deadline(None)) -> tuple[int, ...]:
    """World states reachable with skills, declared failures and disturbances, sorted.
    The enumeration stops as soon as it finds more than MAX_COVERED_STATES of them (not
    after enumerating them all), and at the deadline (LimitReached either way)."""
    return state_space(task, Failures.DECLARED, True, None, MAX_COVERED_STATES, deadline.end,
                       _too_many_to_cover).states


def _too_many_to_cover(max_states: int) -> LimitReached:
    return LimitReached(f"limit reached: more than {max_states:,} reachable world states; "
                        f"covering every one with a plan is not attempted (leave out "
                        f"`complete`, or use `method` backchain)")


def neighbourhood(task: GroundTask, steps) -> tuple[int, ...]:
    """The states of the plan's run, and those one disturbance away from them, sorted."""
    run = [task.initial]
    for skill in steps:
        run.append(skill.apply(run[-1]))
    near = set(run)
    for state in run:
        near.update(d.apply(state) for d in task.disturbances if d.applicable(state))
    return tuple(sorted(near))


# -- covering ------------------------------------------------------------------------------

def _hopeful(task: GroundTask, states, deadline: Deadline) -> frozenset[int] | None:
    """The recoverable states among and after `states`, to spare planner calls from the
    others; None when that takes more than MAX_COVERED_STATES states (the planner then
    decides each state). Drawn from the budget: LimitReached when the deadline passes."""
    try:
        return recoverable(task, states, MAX_COVERED_STATES, deadline.end)
    except LimitReached:
        if deadline.end is not None and time.monotonic() > deadline.end:
            raise
        return None


def cover(task: GroundTask, target: tuple[Literal, ...], states, first: tuple[tuple, ...],
          engine: str, deadline: Deadline) -> Covering:
    """Plans to `target` from every state in `states` not yet covered by a step of `first`."""
    mask = planners.goal_masks(task, target)
    plans = list(first)
    conditions = [step.condition for p in plans for step in rldc.chain_steps(p, mask)]
    calls = unrecoverable = 0
    hopeful = _hopeful(task, states, deadline) if tuple(target) == task.spec.goal else None
    for state in sorted(states):
        if rldc.holds(mask, state) or any(rldc.holds(c, state) for c in conditions):
            continue
        if hopeful is not None and state not in hopeful:
            unrecoverable += 1
            continue
        calls += 1
        try:
            found = plan_within(task, engine, deadline, start=state, goal=target)
        except NoTreeError:
            unrecoverable += 1
            continue
        plans.append(found.steps)
        conditions.extend(step.condition for step in rldc.chain_steps(found.steps, mask))
    return Covering(tuple(plans), calls, unrecoverable)


# -- contingencies -------------------------------------------------------------------------

def contingency_recoveries(task: GroundTask, engine: str, deadline: Deadline,
                           states) -> Recoveries:
    """Per contingency name: covering plans to its `achieve` from the `states` it triggers
    in, and those states."""
    found = {}
    grounded = {c.name: c for c in task.contingencies}
    for contingency in task.spec.contingencies:
        ground = grounded.get(contingency.name)  # absent: its trigger can never hold
        triggered = tuple(s for s in states if ground is not None and ground.triggered(s))
        found[contingency.name] = (cover(task, contingency.achieve, triggered, (), engine,
                                         deadline), triggered)
    return found


def recovery_ends(task: GroundTask, achieve: tuple[Literal, ...], recovery: Covering,
                  starts) -> tuple[int, ...]:
    """The states a recovery's chained RLDC ends in (good weather) from `starts`."""
    mask = planners.goal_masks(task, achieve)
    steps = rldc.merge_chains([rldc.chain_steps(p, mask) for p in recovery.plans])
    ends = {rldc.good_weather_end(steps, mask, start) for start in starts}
    return tuple(sorted(e for e in ends if e is not None))


# -- the method ----------------------------------------------------------------------------

@dataclass(frozen=True)
class PlannerParts:
    """What the planner method's tree is built from."""

    first: planners.Plan  # the plan from the initial state
    mission: tuple[tuple, ...]  # plans to the goal, each a tuple of GroundSkill
    recoveries: Recoveries
    planner_calls: int
    unrecoverable: int  # states the planner proved cannot reach the goal


def check_request(request: Request) -> None:
    registry.load(registry.SHAPES, request.planner_shape, "shape")
    if request.complete and request.planner_shape != "rldc":
        raise InputError(f"`complete` needs `shape` rldc (found `shape` "
                         f"{request.planner_shape})")


def first_round(task: GroundTask, request: Request, deadline: Deadline) -> PlannerParts:
    """One plan, its neighbourhood's recoveries (or with `complete`, every reachable
    state's), and for an RLDC the mission planned on from where the recoveries end."""
    engine, shape = request.planner, request.planner_shape
    first = plan_within(task, engine, deadline)
    plans: tuple[tuple, ...] = (first.steps,)
    calls, unrecoverable = 1, 0
    states = covered_states(task, deadline) if request.complete \
        else neighbourhood(task, first.steps)
    if request.complete:
        mission = cover(task, task.spec.goal, states, plans, engine, deadline)
        plans, calls = mission.plans, calls + mission.planner_calls
        unrecoverable = mission.unrecoverable
    recoveries = contingency_recoveries(task, engine, deadline, states) \
        if task.contingencies and shape != "sequence" else {}
    if shape == "rldc" and recoveries:
        achieve = {c.name: tuple(c.achieve) for c in task.spec.contingencies}
        ends = sorted({e for name, (covering, starts) in recoveries.items()
                       for e in recovery_ends(task, achieve[name], covering, starts)})
        mission = cover(task, task.spec.goal, ends, plans, engine, deadline)
        plans, calls = mission.plans, calls + mission.planner_calls
    calls += sum(covering.planner_calls for covering, _ in recoveries.values())
    return PlannerParts(first, plans, recoveries, calls, unrecoverable)


def planner_tree(task: GroundTask, shape: str, plans, recoveries: Recoveries) -> Node:
    """The planner method's tree from its parts: the mission's plans in the `shape`, with the
    contingencies' recoveries to its left."""
    goal = task.spec.goal
    build_shape = registry.load(registry.SHAPES, shape, "shape")
    tree = build_shape(task, goal, planners.goal_masks(task, goal), plans)
    return _with_contingencies(task, tree, recoveries) if recoveries else tree


def synthesize_planner(task: GroundTask, request: Request = Request()) -> Synthesis:
    """The planner method: plan, shape, cover (optionally), add contingencies."""
    check_request(request)
    began = time.monotonic()
    parts = first_round(task, request, Deadline.after(request.timeout))
    tree = planner_tree(task, request.planner_shape, parts.mission, parts.recoveries)
    return Synthesis("planner", tree, time.monotonic() - began, _details(request, parts))


def _details(request: Request, parts: PlannerParts) -> tuple[tuple[str, str], ...]:
    first = parts.first
    return (("planner", request.planner), ("shape", request.planner_shape),
            ("plan", "; ".join(s.name for s in first.steps)),
            ("plan_length", str(len(first.steps))), ("plans", str(len(parts.mission))),
            ("planner_calls", str(parts.planner_calls)),
            ("unrecoverable_states", str(parts.unrecoverable)),
            ("optimal", "yes" if first.optimal else "no"))


def _with_contingencies(task: GroundTask, mission: Node, recoveries: Recoveries) -> Node:
    by_achieve = {tuple(c.achieve): recoveries[c.name][0] for c in task.spec.contingencies}

    def recover(achieve: tuple[Literal, ...]) -> Node:
        mask = planners.goal_masks(task, tuple(achieve))
        return rldc.rldc_tree(task, tuple(achieve), mask, by_achieve[tuple(achieve)].plans)

    return with_contingencies(task, task.spec, mission, recover)
