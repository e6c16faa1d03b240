"""Tree synthesis front door: an explicit table of methods, and the planner method itself.

The planner method (DESIGN §0 step 3, planner variant, and step 4):
1. one plan from the initial state to the goal, from a unified-planning engine;
2. shaped as an RLDC (default), a plain Sequence (the good-weather baseline, no contingencies)
   or a parallel RLDC;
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
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from btsynth.bt.nodes import Node, depth, size
from btsynth.domain.model import Literal
from btsynth.errors import InputError, LimitReached, NoTreeError, ToolError
from btsynth.synth.planner import rldc
from btsynth.synth.planner import up_planner as planners
from btsynth.synth.result import DEFAULT_MAX_NODES, Synthesis, within_size
from btsynth.task.ground import GroundTask
from btsynth.task.statespace import reachable_states, recoverable

SHAPES = ("rldc", "sequence", "parallel")
MAX_STATES = 100_000  # reachable world states enumerated for covering plans


@dataclass(frozen=True)
class PlannerOptions:
    engine: str = planners.DEFAULT_ENGINE
    shape: str = "rldc"
    timeout: float | None = None  # seconds for all planner calls together
    complete: bool = False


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
            raise ToolError(f"planner {engine} timed out: the --timeout budget is spent")
        return remaining


@dataclass(frozen=True)
class Covering:
    """Plans chained into one RLDC, and what covering them took."""

    plans: tuple[tuple, ...]  # each a tuple of GroundSkill
    planner_calls: int
    unrecoverable: int  # states the planner proved cannot reach the target


# -- reachable states --------------------------------------------------------------------------

def covered_states(task: GroundTask) -> tuple[int, ...]:
    """World states reachable with skills, declared failures and disturbances, sorted."""
    states = reachable_states(task, "declared", True)
    if len(states) > MAX_STATES:
        raise LimitReached(f"{len(states)} reachable world states (more than {MAX_STATES}); "
                           "covering every one with a plan is not attempted")
    return states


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
    others; None when that takes more than MAX_STATES states (the planner then decides each
    state). Drawn from the budget: LimitReached when the deadline passes."""
    try:
        return recoverable(task, states, MAX_STATES, deadline.end)
    except LimitReached:
        if deadline.end is not None and time.monotonic() > deadline.end:
            raise
        return None


def cover(task: GroundTask, target: tuple[Literal, ...], states, first: tuple[tuple, ...],
          options: PlannerOptions, deadline: Deadline) -> Covering:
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
            found = planners.plan(task, engine=options.engine, start=state, goal=target,
                                  timeout=deadline.left(options.engine))
        except NoTreeError:
            unrecoverable += 1
            continue
        plans.append(found.steps)
        conditions.extend(step.condition for step in rldc.chain_steps(found.steps, mask))
    return Covering(tuple(plans), calls, unrecoverable)


# -- contingencies -------------------------------------------------------------------------

def _contingency_recoveries(task: GroundTask, options: PlannerOptions, deadline: Deadline,
                            states) -> dict[str, tuple[Covering, tuple[int, ...]]]:
    """Per contingency name: its covering plans, and the states they start from."""
    found = {}
    grounded = {c.name: c for c in task.contingencies}
    for contingency in task.spec.contingencies:
        ground = grounded.get(contingency.name)  # absent: its trigger can never hold
        triggered = tuple(s for s in states if ground is not None and ground.triggered(s))
        found[contingency.name] = (cover(task, contingency.achieve, triggered, (), options,
                                         deadline), triggered)
    return found


def _recovery_ends(task: GroundTask, achieve: tuple[Literal, ...], recovery: Covering,
                   starts) -> tuple[int, ...]:
    """The states the recovery's chained RLDC ends in (good weather), from its trigger states."""
    mask = planners.goal_masks(task, achieve)
    steps = rldc.merge_chains([rldc.chain_steps(p, mask) for p in recovery.plans])
    ends = {rldc.good_weather_end(steps, mask, start) for start in starts}
    return tuple(sorted(e for e in ends if e is not None))


# -- the planner method --------------------------------------------------------------------

def _check_options(options: PlannerOptions) -> None:
    if options.shape not in SHAPES:
        raise InputError(f"--shape must be one of {', '.join(SHAPES)}, found '{options.shape}'")
    if options.complete and options.shape != "rldc":
        raise InputError(f"--complete needs --shape rldc (found --shape {options.shape})")


def _mission_tree(task: GroundTask, options: PlannerOptions, plans) -> Node:
    goal = task.spec.goal
    mask = planners.goal_masks(task, goal)
    if options.shape == "sequence":
        return rldc.sequence_tree(task, plans[0])
    if options.shape == "parallel":
        return rldc.parallel_tree(task, goal, mask, plans[0])
    return rldc.rldc_tree(task, goal, mask, plans)


def synthesize_planner(task: GroundTask, options: PlannerOptions = PlannerOptions()) -> Synthesis:
    """The planner method: plan, shape, cover (optionally), add contingencies."""
    _check_options(options)
    began = time.monotonic()
    deadline = Deadline.after(options.timeout)
    first = planners.plan(task, engine=options.engine, timeout=deadline.left(options.engine))
    plans: tuple[tuple, ...] = (first.steps,)
    calls, unrecoverable = 1, 0
    uses_contingencies = bool(task.contingencies) and options.shape != "sequence"
    states = covered_states(task) if options.complete else neighbourhood(task, first.steps)
    if options.complete:
        mission = cover(task, task.spec.goal, states, plans, options, deadline)
        plans, calls, unrecoverable = mission.plans, calls + mission.planner_calls, \
            mission.unrecoverable
    recoveries = _contingency_recoveries(task, options, deadline, states) \
        if uses_contingencies else {}
    if options.shape == "rldc" and recoveries:
        achieve = {c.name: c.achieve for c in task.spec.contingencies}
        ends = sorted({e for name, (covering, starts) in recoveries.items()
                       for e in _recovery_ends(task, achieve[name], covering, starts)})
        mission = cover(task, task.spec.goal, ends, plans, options, deadline)
        plans, calls = mission.plans, calls + mission.planner_calls
    tree = _mission_tree(task, options, plans)
    if recoveries:
        tree = _with_contingencies(task, tree, recoveries)
        calls += sum(c.planner_calls for c, _ in recoveries.values())
    details = _details(options, first, len(plans), calls, unrecoverable)
    return Synthesis("planner", tree, time.monotonic() - began, details)


def _details(options: PlannerOptions, first: planners.Plan, plans: int, calls: int,
             unrecoverable: int) -> tuple[tuple[str, str], ...]:
    return (("planner", options.engine), ("shape", options.shape),
            ("plan", "; ".join(s.name for s in first.steps)),
            ("plan_length", str(len(first.steps))), ("plans", str(plans)),
            ("planner_calls", str(calls)), ("unrecoverable_states", str(unrecoverable)),
            ("optimal", "yes" if first.optimal else "no"))


def _recovery_tree(task: GroundTask, achieve: tuple[Literal, ...], covering: Covering) -> Node:
    mask = planners.goal_masks(task, achieve)
    return rldc.rldc_tree(task, achieve, mask, covering.plans)


def _with_contingencies(task: GroundTask, mission: Node, recoveries) -> Node:
    from btsynth.synth.backchain.contingency import with_contingencies

    by_achieve = {tuple(c.achieve): recoveries[c.name][0] for c in task.spec.contingencies}

    def recover(achieve: tuple[Literal, ...]) -> Node:
        return _recovery_tree(task, tuple(achieve), by_achieve[tuple(achieve)])

    return with_contingencies(task, task.spec, mission, recover)


# -- the planner method's parts, for robust synthesis (`btsynth.synth.robust.planner`) -----

def contingency_recoveries(task: GroundTask, options: PlannerOptions, deadline: Deadline,
                           states) -> dict[str, tuple[Covering, tuple[int, ...]]]:
    """Per contingency name: covering plans to its `achieve` from the `states` it triggers in."""
    return _contingency_recoveries(task, options, deadline, states)


def recovery_ends(task: GroundTask, achieve: tuple[Literal, ...], recovery: Covering,
                  starts) -> tuple[int, ...]:
    """The states a recovery's chained RLDC ends in (good weather) from `starts`."""
    return _recovery_ends(task, achieve, recovery, starts)


def planner_tree(task: GroundTask, options: PlannerOptions, plans,
                 recoveries: dict[str, tuple[Covering, tuple[int, ...]]]) -> Node:
    """The planner method's tree from its parts: the mission's plans shaped by
    `options.shape`, with the contingencies' recoveries to its left."""
    tree = _mission_tree(task, options, plans)
    return _with_contingencies(task, tree, recoveries) if recoveries else tree


# -- the table -----------------------------------------------------------------------------

@dataclass(frozen=True)
class Request:
    """Everything `generate` may be asked; each method reads what applies to it."""

    method: str = "backchain"
    engine: str | None = None
    shape: str | None = None
    timeout: float | None = None
    complete: bool = False
    # robust synthesis (`btsynth.synth.robust.loop`): verify, cover what does not converge, repeat
    robust: bool = False
    start: str | None = None  # regime flags; None: the spec's `verify:` block, else defaults
    failures: str | None = None
    disturbances: str | None = None
    max_rounds: int | None = None  # None: robust.DEFAULT_MAX_ROUNDS
    max_nodes: int | None = DEFAULT_MAX_NODES  # the largest tree any method may build


def _run_backchain(task: GroundTask, request: Request) -> Synthesis:
    from btsynth.synth.backchain.expander import synthesize

    for flag, value in (("--planner", request.engine), ("--shape", request.shape)):
        if value is not None:
            raise InputError(f"{flag} applies to --method planner, not --method backchain")
    return synthesize(task, complete=request.complete, timeout=request.timeout)


def _run_planner(task: GroundTask, request: Request) -> Synthesis:
    options = PlannerOptions(engine=request.engine or planners.DEFAULT_ENGINE,
                             shape=request.shape or "rldc", timeout=request.timeout,
                             complete=request.complete)
    return synthesize_planner(task, options)


METHODS: dict[str, Callable[[GroundTask, Request], Synthesis]] = {
    "backchain": _run_backchain,
    "planner": _run_planner,
}


def notes(task: GroundTask) -> tuple[str, ...]:
    """What a user should know about a tree synthesized for `task`, beyond its summary."""
    from btsynth.synth.backchain.contingency import never_triggered

    return tuple(f"contingency '{name}' never triggers (its condition can never hold): the "
                 f"tree has no branch for it" for name in never_triggered(task))


def generate(task: GroundTask, request: Request = Request()) -> Synthesis:
    """Synthesize a tree for the task with the requested method."""
    method = METHODS.get(request.method)
    if method is None:
        raise InputError(f"--method must be one of {', '.join(METHODS)}, found "
                         f"'{request.method}'")
    if request.robust:
        from btsynth.synth.robust.loop import synthesize_robust

        return synthesize_robust(task, request).synthesis
    result = method(task, request)
    within_size(result.tree, request.max_nodes)
    return result


def summary(result: Synthesis) -> str:
    """The one-line report: method, nodes, depth, seconds."""
    extra = dict(result.details)
    label = result.method
    if "shape" in extra:
        label = f"{label} ({extra['planner']}, {extra['shape']})"
    if extra.get("robust") == "yes" and "rounds" in extra:
        label = f"{label}, robust after {extra['rounds']} round(s)"
    return (f"{label}: {size(result.tree)} nodes, depth {depth(result.tree)}, "
            f"{result.seconds:.2f} s")
