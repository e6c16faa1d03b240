"""Monte-Carlo simulation of a tree in its world (docs/design.md §5), tick by tick.

A run starts from the initial state (or, `--from all`, a reachable state drawn at random),
ticks the tree until the root returns SUCCESS or FAILURE or `max_ticks` pass, and between two
ticks lets at most one applicable disturbance fire. Every random number comes from one
`random.Random(seed)`, drawn in a fixed order: an action that completes with more than one
possible outcome draws one number; after a RUNNING tick with at least one applicable
disturbance, one number decides which (if any) fires. Two engines tick the tree — ours
(`btsynth.sim.tick`) and BehaviorTree.CPP (`btsynth.sim.btcpp`) — and, given the same seed,
draw the same numbers in the same order, so their traces are identical.
"""

from __future__ import annotations

import random
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

from btsynth import registry
from btsynth.bt.nodes import Node, Status
from btsynth.common import Event, RunOutcome, Start, StepKind
from btsynth.errors import InputError, LimitReached
from btsynth.limits import MAX_START_STATES, MAX_TICKS
from btsynth.sim.outcomes import (
    EVENT_WORDS,
    Draw,
    Probabilities,
    draw_index,
    outcome_weights,
)
from btsynth.sim.tick import compile_tree
from btsynth.task.ground import GroundTask
from btsynth.task.regime import Regime
from btsynth.task.statespace import state_space

SUCCESS, FAILED, FALSE_SUCCESS, TIMEOUT = (RunOutcome.SUCCESS, RunOutcome.FAILED,
                                          RunOutcome.FALSE_SUCCESS, RunOutcome.TIMEOUT)


@dataclass(frozen=True)
class TickRecord:
    tick: int
    added: tuple[str, ...]  # atoms the tick made true
    removed: tuple[str, ...]
    events: tuple[str, ...]  # "Pick(box, origin): grasp_missed", in the order they happened
    running: tuple[str, ...]  # actions running after the tick, sorted
    status: str  # root status
    disturbance: str | None = None  # fired after the tick
    disturbance_added: tuple[str, ...] = ()
    disturbance_removed: tuple[str, ...] = ()
    choices: tuple[int, ...] = ()  # outcome indices drawn during the tick, in order
    disturbance_index: int | None = None  # the fired disturbance, in task.disturbances

    def render(self) -> str:
        changes = [f"+{a}" for a in self.added] + [f"-{a}" for a in self.removed]
        parts = [f"tick {self.tick:>4}: {self.status:<7}"]
        if self.events:
            parts.append("; ".join(self.events))
        if changes:
            parts.append(" ".join(changes))
        if self.running:
            parts.append("running: " + ", ".join(self.running))
        line = " | ".join(parts)
        if self.disturbance is not None:
            dchanges = [f"+{a}" for a in self.disturbance_added] + \
                       [f"-{a}" for a in self.disturbance_removed]
            shown = " ".join(dchanges) or "no change"
            line += f"\n           disturbance {self.disturbance}: {shown}"
        return line


@dataclass(frozen=True)
class RunResult:
    index: int
    outcome: RunOutcome
    ticks: int
    start: str  # the start state, described
    final: str
    trace: tuple[TickRecord, ...] = ()
    start_world: int = 0  # the same states as bitsets
    final_world: int = 0


@dataclass(frozen=True)
class SimulationReport:
    engine: str
    seed: int
    max_ticks: int
    regime: Regime
    runs: tuple[RunResult, ...]

    def count(self, outcome: str) -> int:
        return sum(1 for r in self.runs if r.outcome == outcome)

    @property
    def success_rate(self) -> float:
        return self.count(SUCCESS) / len(self.runs) if self.runs else 0.0

    def mean_ticks(self, outcome: str = SUCCESS) -> float | None:
        ticks = [r.ticks for r in self.runs if r.outcome == outcome]
        return sum(ticks) / len(ticks) if ticks else None


class Session(Protocol):
    """One run's worth of a ticking engine (fresh tree memory)."""

    def tick(self, world: int, draw: Draw) -> tuple[Status, int, tuple[str, ...], tuple[str, ...]]:
        """(root status, world after, events, running actions after) of one tick."""

    def halt(self) -> None:
        """Stop a run that timed out (halt whatever is running)."""


class Engine(Protocol):
    name: str

    def session(self) -> Session: ...


def _diff(task: GroundTask, before: int, after: int) -> tuple[tuple[str, ...], tuple[str, ...]]:
    added = tuple(str(a) for a in task.true_atoms(after & ~before))
    removed = tuple(str(a) for a in task.true_atoms(before & ~after))
    return added, removed


def disturbance_weights(task: GroundTask, probabilities: Probabilities) -> tuple[float, ...]:
    return tuple(d.probability if d.probability is not None else probabilities.disturbance
                 for d in task.disturbances)


def draw_disturbance(task: GroundTask, rng: random.Random, weights: Sequence[float],
                      world: int) -> int | None:
    """The index of at most one applicable disturbance; one random number when any is
    applicable."""
    applicable = [i for i, d in enumerate(task.disturbances) if d.applicable(world)]
    if not applicable:
        return None
    options = [weights[i] for i in applicable]
    options.append(max(0.0, 1.0 - sum(options)))  # the last option: no disturbance
    pick = draw_index(rng, options)
    return applicable[pick] if pick < len(applicable) else None


DEADLINE_EVERY = 256  # ticks of one run between two looks at the clock


def out_of_time(deadline: float | None, runs_done: int, runs: int | None = None) -> None:
    """LimitReached once `deadline` (time.monotonic()) has passed, with the runs done."""
    if deadline is not None and time.monotonic() > deadline:
        of = f" of {runs:,}" if runs is not None else ""
        raise LimitReached(f"limit reached: `timeout` ran out after {runs_done:,} run(s)"
                           f"{of}", "timeout")


def run_once(engine: Engine, task: GroundTask, regime: Regime, rng: random.Random,
             probabilities: Probabilities, max_ticks: int, index: int, start: int,
             trace: bool, deadline: float | None = None) -> RunResult:
    """Run `index` (the runs before it are done), ticked until it ends or `max_ticks`;
    LimitReached at `deadline` (time.monotonic())."""
    session = engine.session()
    drawn: list[int] = []

    def draw(weights: Sequence[float]) -> int:
        drawn.append(draw_index(rng, weights))
        return drawn[-1]

    d_weights = disturbance_weights(task, probabilities)
    world, records = start, []
    for tick in range(1, max_ticks + 1):
        if not tick % DEADLINE_EVERY:
            out_of_time(deadline, index)
        drawn.clear()
        status, after, events, running = session.tick(world, draw)
        fired_index = draw_disturbance(task, rng, d_weights, after) \
            if status == Status.RUNNING and regime.with_disturbances else None
        fired = task.disturbances[fired_index] if fired_index is not None else None
        disturbed = fired.apply(after) if fired is not None else after
        if trace:
            added, removed = _diff(task, world, after)
            dadded, dremoved = _diff(task, after, disturbed)
            records.append(TickRecord(tick, added, removed, events, running,
                                      Status(status).name, fired.label if fired else None,
                                      dadded, dremoved, tuple(drawn), fired_index))
        world = disturbed
        if status != Status.RUNNING:
            if status == Status.FAILURE:
                outcome = FAILED
            else:
                outcome = SUCCESS if task.goal_holds(world) else FALSE_SUCCESS
            return RunResult(index, outcome, tick, task.describe(start), task.describe(world),
                             tuple(records), start, world)
    session.halt()
    return RunResult(index, TIMEOUT, max_ticks, task.describe(start), task.describe(world),
                     tuple(records), start, world)


def _start_states(task: GroundTask, regime: Regime, max_states: int,
                  deadline: float | None) -> tuple[int, ...]:
    return state_space(task, regime.failures, regime.with_disturbances, None, max_states,
                       deadline, _too_many_starts).states


def _too_many_starts(max_states: int) -> LimitReached:
    return LimitReached(f"limit reached: more than {max_states:,} reachable world states to "
                        f"draw start states from (raise `max_states`, or start `from` init)",
                        "max_states")


def simulate(engine: Engine, task: GroundTask, regime: Regime = Regime(), runs: int = 100,
             seed: int = 0, probabilities: Probabilities = Probabilities(),
             max_ticks: int = MAX_TICKS, trace: bool = False,
             progress: Callable[[int], None] | None = None,
             max_states: int = MAX_START_STATES,
             deadline: float | None = None) -> SimulationReport:
    """`runs` seeded runs of the engine's tree; the same seed gives the same runs.
    From all, the starts are drawn from the reachable world states: LimitReached when there
    are more than `max_states` of them (found before enumerating them all). LimitReached at
    `deadline` (time.monotonic()), while enumerating the starts or ticking the runs."""
    if runs < 1:
        raise InputError(f"`runs` must be at least 1; found {runs}")
    if max_ticks < 1:
        raise InputError(f"`max_ticks` must be at least 1; found {max_ticks}")
    if max_states < 1:
        raise InputError(f"`max_states` must be at least 1; found {max_states}")
    rng = random.Random(seed)
    starts = _start_states(task, regime, max_states, deadline) \
        if regime.start == Start.ALL else (task.initial,)
    results = []
    for i in range(runs):
        out_of_time(deadline, i, runs)
        start = starts[rng.randrange(len(starts))] if len(starts) > 1 else starts[0]
        results.append(run_once(engine, task, regime, rng, probabilities, max_ticks, i, start,
                                trace, deadline))
        if progress is not None:
            progress(i + 1)
    return SimulationReport(engine.name, seed, max_ticks, regime, tuple(results))


# ---------------------------------------------------------------- our engine


class OurEngine:
    """The project's tick engine (`btsynth.sim.tick`) as a simulation engine."""

    name = "ours"

    def __init__(self, tree: Node, task: GroundTask, regime: Regime,
                 probabilities: Probabilities = Probabilities(), source: str | None = None,
                 deadline: float | None = None):
        self.task = task
        self.exe = compile_tree(tree, task, regime.failures, source, deadline=deadline)
        self.names = tuple(action_label(info) for info in self.exe.actions)
        self.weights = tuple(outcome_weights(info.skill, tuple(info.outcomes), probabilities)
                             for info in self.exe.actions)

    def session(self) -> _OurSession:
        return _OurSession(self)


def action_label(info) -> str:
    skill = getattr(info, "skill", None)
    name = getattr(skill, "name", None)
    return name if isinstance(name, str) else (info.node.name or info.node.kind)


class _OurSession:
    def __init__(self, engine: OurEngine):
        self.engine = engine
        self.memory = engine.exe.initial_memory

    def tick(self, world: int, draw: Draw):
        engine = self.engine
        log: list = []

        def choose(action: int, n_outcomes: int) -> int:
            weights = engine.weights[action]
            if len(weights) != n_outcomes:
                raise AssertionError(f"engine offers {n_outcomes} outcomes for "
                                     f"{engine.names[action]}, expected {len(weights)}")
            return draw(weights)

        status, after, self.memory = engine.exe.tick(world, self.memory, choose, log)
        events = tuple(_event_text(engine.names, engine.exe.actions, e) for e in log
                       if e[0] != Event.RUNNING)
        running = tuple(sorted(engine.names[i] for i in engine.exe.running_actions(self.memory)))
        return Status(status), after, events, running

    def halt(self) -> None:
        self.memory = self.engine.exe.initial_memory


def _event_text(names, actions, event) -> str:
    kind, index = event[0], event[1]
    if kind == Event.COMPLETE:
        return f"{names[index]}: {actions[index].outcomes[event[2]]}"
    return f"{names[index]}: {EVENT_WORDS.get(kind, kind)}"


def make_engine(name: str, tree: Node, task: GroundTask, regime: Regime,
                probabilities: Probabilities = Probabilities(), source: str | None = None,
                deadline: float | None = None):
    """The simulation engine called `name` in `registry.ENGINES` ("ours" or "btcpp").
    LimitReached at `deadline` (time.monotonic()) while compiling the tree."""
    engine = registry.load(registry.ENGINES, name, "engine")
    ours = OurEngine(tree, task, regime, probabilities, source, deadline)  # the same input
    return ours if engine is OurEngine else engine(tree, task, regime, probabilities)  # checks


@dataclass(frozen=True)
class ReplayedStep:
    world_before: int
    status: str  # root status after a tick; "" after a disturbance
    world_after: int


@dataclass(frozen=True)
class RecordedStep:
    """One event of a recorded run, as `replay` takes it (a verifier's counterexample step
    has the same fields)."""

    event: str  # "tick" | "disturbance"
    status: str  # root status after a tick; "" for a disturbance
    choices: tuple[int, ...] = ()
    disturbance: int | None = None


def recorded_steps(run: RunResult) -> tuple[RecordedStep, ...]:
    """The events of a traced run, for `replay`: each tick, then the disturbance it fired."""
    steps: list[RecordedStep] = []
    for record in run.trace:
        steps.append(RecordedStep(StepKind.TICK, record.status, record.choices))
        if record.disturbance_index is not None:
            steps.append(RecordedStep(StepKind.DISTURBANCE, "", (), record.disturbance_index))
    return tuple(steps)


def _drawing_from(pending: list[int]) -> Callable[[Sequence[float]], int]:
    """An outcome draw that hands out the recorded choices `pending` in order (consuming them)."""

    def scripted(weights: Sequence[float]) -> int:
        if not pending:
            raise ValueError("the engine drew more outcomes than the run recorded")
        return pending.pop(0)
    return scripted


def replay(engine: Engine, task: GroundTask, start: int, steps) -> tuple[ReplayedStep, ...]:
    """Re-enact a recorded run (e.g. a verifier counterexample) in an engine.

    `steps` have `event` ("tick" or "disturbance"), `choices` (the outcome indices drawn
    during a tick, in order) and `disturbance` (an index into task.disturbances). Raises
    ValueError when the engine asks for a different number of outcome choices than recorded.
    """
    return replay_in_session(engine.session(), task, start, steps)


def replay_in_session(session: Session, task: GroundTask, start: int, steps
                      ) -> tuple[ReplayedStep, ...]:
    """`replay` in a session the caller made (to attach a logger to it first)."""
    world, replayed = start, []
    for step in steps:
        if step.event == StepKind.DISTURBANCE:
            after = task.disturbances[step.disturbance].apply(world)
            replayed.append(ReplayedStep(world, "", after))
        else:
            pending = list(step.choices)
            status, after, _, _ = session.tick(world, _drawing_from(pending))
            if pending:
                raise ValueError("the engine drew fewer outcomes than the run recorded")
            replayed.append(ReplayedStep(world, Status(status).name, after))
        world = after
    return tuple(replayed)
