"""The convergence verifier (docs/design.md §6): every run, every outcome, every disturbance.

`verify(task, tree, regime)` explores R, the configurations reachable from the start
configurations (`explore.py`), and decides with the one analysis of it (`analysis.py`):

- a tick whose root status is FAILURE in a recoverable world state is a **dead end**;
- a tick whose root status is SUCCESS while the goal is false is a **false success**;
- a configuration with a recoverable world whose nominal continuation (every completing
  action succeeds, no disturbance fires) never reaches goal-SUCCESS is a **livelock**, even
  where a failure or a disturbance would have let the tree out: a run without any is fair.

The tree converges when there is none of them. Each violation comes with the shortest run
from a start configuration that shows it (re-enacted tick by tick with the recorded choices,
so every step says which action was ticked and with which outcome); a livelock's run ends in
a lasso, its nominal ticks up to the first configuration met twice.

Speed (blocksworld with 7 blocks from all states: 90,278 configurations in about 1 s of CPU
on a shared 2-core machine, some 90,000 configurations a second): the state space
(`statespace.py`) takes about a third, the search about two fifths, the analysis (with the
figures) about a fifth. The search ticks the tree for only 2-3% of the configurations: the
other ones reuse a memoised tick (`explore.py`). World states are big integers whose set and
dictionary operations cost a cache miss each: the passes over all states or configurations
keep them few.
The garbage collector is paused while the graph is built (it would find nothing to free).
Memory: 160-225 bytes per configuration kept, 325-390 at the peak (`explore.py`).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from itertools import pairwise
from typing import Any

from btsynth.bt.codegen import collector_paused
from btsynth.bt.nodes import Node, Status
from btsynth.common import EVENTS, Event, Start, StepKind, Verdict
from btsynth.limits import MAX_CONFIGURATIONS
from btsynth.progress import Progress
from btsynth.sim.tick import compile_tree
from btsynth.task.ground import GroundTask
from btsynth.task.regime import Regime
from btsynth.task.statespace import Recoverability, StateSpace, reachable_states, state_space
from btsynth.verify.analysis import (
    DEAD_END,
    FALSE_SUCCESS,
    LIVELOCK,
    Analysis,
    Uncovered,
    analyse,
)
from btsynth.verify.explore import NO_PARENT, ConfigGraph, explore, replay_choices

__all__ = ["CONVERGES", "DOES_NOT_CONVERGE", "DEAD_END", "FALSE_SUCCESS", "LIVELOCK",
           "Step", "Violation", "Verification", "verify",
           "verify_executable", "verify_closed_loop", "ClosedLoop", "start_worlds",
           "regime_space", "describe_tick"]

CONVERGES, DOES_NOT_CONVERGE = Verdict.CONVERGES, Verdict.DOES_NOT_CONVERGE


@dataclass(frozen=True)
class Step:
    """One event of a counterexample run."""

    world: tuple[str, ...]  # atoms true before the event
    event: str  # "tick" | "disturbance"
    action: str  # the action(s) ticked, " | "-separated, or the disturbance; "" if none
    outcome: str  # what happened to each of them, in the same order
    status: str  # root status after a tick (RUNNING, SUCCESS, FAILURE); "" for a disturbance
    world_after: tuple[str, ...]
    choices: tuple[int, ...] = ()  # outcome indices drawn during the tick, in order
    disturbance: int | None = None  # index into task.disturbances

    def to_json(self) -> dict:
        return {"world": list(self.world), "event": self.event, "action": self.action,
                "outcome": self.outcome, "status": self.status,
                "world_after": list(self.world_after), "choices": list(self.choices),
                "disturbance": self.disturbance}


@dataclass(frozen=True)
class Violation:
    kind: str  # dead_end | false_success | livelock
    count: int  # configurations (livelock) or ticks (dead end, false success) showing it
    explanation: str
    counterexample: tuple[Step, ...]
    # livelock: the index of the counterexample's step where the repeating nominal ticks
    # begin (every step from there on is a tick in which every skill succeeded); None when
    # the run does not loop
    loop_starts_at: int | None = None

    def to_json(self) -> dict:
        return {"kind": self.kind, "count": self.count, "explanation": self.explanation,
                "counterexample": [s.to_json() for s in self.counterexample],
                "loop_starts_at": self.loop_starts_at}


@dataclass(frozen=True)
class Verification:
    verdict: Verdict
    regime: Regime
    configurations: int
    world_states: int  # distinct world states in R
    region_of_attraction: int  # start world states from which the tree converges
    states_considered: int  # start world states
    # ticks to goal after the last failure or disturbance: the longest nominal continuation
    # (every skill succeeding, no disturbance) from any configuration of R to goal-SUCCESS;
    # None when the tree does not converge
    worst_case_ticks: int | None
    seconds: float
    violations: tuple[Violation, ...]
    counterexample: tuple[Step, ...]  # the shortest of the violations' counterexamples
    unrecoverable_states: int  # world states met in R from which the goal is unreachable
    unrecoverable_examples: tuple[str, ...] = ()
    tick_edges: int = 0
    disturbance_edges: int = 0
    acyclic: bool | None = None  # tick graph on R acyclic; None: not computed (no convergence)
    # the world states from which the tree does not converge, by kind (robust synthesis)
    uncovered: Uncovered = field(default=Uncovered(), compare=False, repr=False)

    @property
    def converges(self) -> bool:
        return self.verdict == CONVERGES

    @property
    def loop_starts_at(self) -> int | None:
        """Where the loop of `counterexample` starts, when it is a livelock's lasso."""
        for violation in self.violations:
            if violation.counterexample == self.counterexample:
                return violation.loop_starts_at
        return None

    @property
    def configurations_per_second(self) -> float:
        return self.configurations / self.seconds if self.seconds > 0 else float("inf")

    def to_json(self) -> dict:
        return {"verdict": self.verdict,
                "regime": {"start": self.regime.start, "failures": self.regime.failures,
                           "disturbances": self.regime.disturbances},
                "configurations": self.configurations, "world_states": self.world_states,
                "region_of_attraction": self.region_of_attraction,
                "states_considered": self.states_considered,
                "worst_case_ticks": self.worst_case_ticks, "acyclic": self.acyclic,
                "seconds": round(self.seconds, 6), "tick_edges": self.tick_edges,
                "disturbance_edges": self.disturbance_edges,
                "unrecoverable_states": self.unrecoverable_states,
                "unrecoverable_examples": list(self.unrecoverable_examples),
                "violations": [v.to_json() for v in self.violations],
                "counterexample": [s.to_json() for s in self.counterexample],
                "loop_starts_at": self.loop_starts_at}


def start_worlds(task: GroundTask, regime: Regime) -> tuple[int, ...]:
    if regime.start == Start.INIT:
        return (task.initial,)
    return reachable_states(task, regime.failures, regime.with_disturbances)


def regime_space(task: GroundTask, regime: Regime, max_states: int | None = None,
                 deadline: float | None = None,
                 progress: Progress | None = None) -> StateSpace:
    """Every world state the closed loop can see under `regime`, and which are recoverable
    (`progress` hears how many were found, now and then)."""
    return state_space(task, regime.failures, regime.with_disturbances, None, max_states,
                       deadline, progress=progress)


def verify(task: GroundTask, tree: Node, regime: Regime = Regime(),
           max_configurations: int = MAX_CONFIGURATIONS,
           source: str | None = None, timeout: float | None = None,
           progress: Progress | None = None) -> Verification:
    """Prove that `tree` converges in `task` under `regime`, or find the shortest violation.

    `source` names the tree file in error messages. LimitReached when R has more than
    `max_configurations` configurations, or after `timeout` seconds (no verdict is claimed).
    `progress` hears how many configurations a large search has explored so far.
    """
    return verify_closed_loop(task, tree, regime, max_configurations, source, timeout,
                              progress)[0]


@dataclass(frozen=True)
class ClosedLoop:
    """What a verdict was computed on: the compiled tree, R with its edges, the analysis."""

    exe: Any  # an Executable, or anything with its interface
    graph: ConfigGraph
    analysis: Analysis


def verify_closed_loop(task: GroundTask, tree: Node, regime: Regime = Regime(),
                       max_configurations: int = MAX_CONFIGURATIONS,
                       source: str | None = None, timeout: float | None = None,
                       progress: Progress | None = None
                       ) -> tuple[Verification, ClosedLoop]:
    """`verify`, with the closed loop it decided on (to export it, say)."""
    began = time.perf_counter()
    deadline = None if timeout is None else time.monotonic() + timeout
    exe = compile_tree(tree, task, regime.failures, source, deadline=deadline)
    left = None if deadline is None else deadline - time.monotonic()
    return _verify(exe, task, regime, max_configurations, began, left, progress)


def verify_executable(exe, task: GroundTask, regime: Regime = Regime(),
                      max_configurations: int = MAX_CONFIGURATIONS,
                      began: float | None = None,
                      timeout: float | None = None,
                      progress: Progress | None = None) -> Verification:
    """`verify` for an already compiled tree (anything with the `compile_tree` interface).

    Every start world state needs a configuration of its own, so `max_configurations` also
    bounds the world states `--from all` enumerates, and each recoverability search."""
    return _verify(exe, task, regime, max_configurations, began, timeout, progress)[0]


def _verify(exe, task: GroundTask, regime: Regime, max_configurations: int,
            began: float | None, timeout: float | None,
            progress: Progress | None) -> tuple[Verification, ClosedLoop]:
    began = time.perf_counter() if began is None else began
    deadline = None if timeout is None else time.monotonic() + timeout
    with collector_paused():
        if regime.start == Start.ALL:
            space = regime_space(task, regime, max_configurations, deadline, progress)
            starts = space.states
            recoverability = Recoverability(task, space, max_configurations, deadline)
        else:
            starts, recoverability = (task.initial,), Recoverability(task, None,
                                                                     max_configurations,
                                                                     deadline)
        graph = explore(exe, task, starts, regime.with_disturbances, max_configurations,
                        deadline, progress)
        analysis = analyse(task, graph, recoverability)
        result = _figures(exe, task, regime, graph, analysis)
    seconds = time.perf_counter() - began
    return Verification(seconds=seconds, **result), ClosedLoop(exe, graph, analysis)




# ---------------------------------------------------------------- verdict and figures


def _violations(exe, task: GroundTask, graph: ConfigGraph,
                analysis: Analysis) -> tuple[Violation, ...]:
    violations = []
    for kind in (DEAD_END, FALSE_SUCCESS):
        terminals = [t for t, k in enumerate(analysis.terminal_kinds) if k == kind]
        if terminals:
            violations.append(_terminal_violation(exe, task, graph, kind, terminals,
                                                  len(analysis.sources[kind])))
    if analysis.livelocked:
        violations.append(_livelock_violation(exe, task, graph, analysis))
    return tuple(violations)


def _figures(exe, task: GroundTask, regime: Regime, graph: ConfigGraph,
             analysis: Analysis) -> dict:
    """Verdict and figures, from the one analysis of R (`analysis.py`)."""
    violations = _violations(exe, task, graph, analysis)
    worlds = graph.world
    unrecoverable = analysis.uncovered.unrecoverable
    return dict(
        verdict=DOES_NOT_CONVERGE if violations else CONVERGES, regime=regime,
        configurations=graph.size, world_states=len(set(worlds)),
        region_of_attraction=len(analysis.region),
        states_considered=len(set(graph.starts)),  # one start configuration per world
        worst_case_ticks=analysis.worst_case_ticks,
        violations=violations,
        counterexample=min((v.counterexample for v in violations), key=len, default=()),
        unrecoverable_states=len(unrecoverable),
        unrecoverable_examples=tuple(task.describe(w) for w in unrecoverable[:5]),
        tick_edges=len(graph.tick_target), disturbance_edges=len(graph.dist_target),
        acyclic=None if violations else _acyclic(graph),
        uncovered=analysis.uncovered)


def _acyclic(graph: ConfigGraph) -> bool:
    """Whether the tick edges of R (any outcome) form no cycle (Kahn's algorithm)."""
    n = graph.size
    first, count = graph.tick_first.tolist(), graph.tick_count.tolist()
    target = graph.tick_target.tolist()
    in_degree = [0] * n
    for t in target:
        if t >= 0:
            in_degree[t] += 1
    order = [c for c in range(n) if in_degree[c] == 0]
    for c in order:  # grows while it is walked
        for t in target[first[c]:first[c] + count[c]]:
            if t >= 0:
                in_degree[t] -= 1
                if in_degree[t] == 0:
                    order.append(t)
    return len(order) == n


# ---------------------------------------------------------------- counterexamples


def _action_name(info) -> str:
    skill = getattr(info, "skill", None)
    name = getattr(skill, "name", None)
    if isinstance(name, str):
        return name
    node = info.node
    return node.name or node.kind


_EVENT_TEXT = {kind: words.explained for kind, words in EVENTS.items()}


def describe_tick(exe, task: GroundTask, world: int, memory, choices: tuple[int, ...]):
    """Re-run one tick with the recorded choices: (Step, memory after)."""
    log: list = []
    status, new_world, new_memory = exe.tick(world, memory, replay_choices(choices), log)
    order: list[int] = []
    texts: dict[int, list[str]] = {}
    for event in log:
        index = event[1]
        if index not in texts:
            order.append(index)
            texts[index] = []
        if event[0] == Event.COMPLETE:
            texts[index].append(exe.actions[index].outcomes[event[2]])
        else:
            texts[index].append(_EVENT_TEXT.get(event[0], event[0]))
    names = [_action_name(exe.actions[i]) for i in order]
    step = Step(tuple(map(str, task.true_atoms(world))), StepKind.TICK, " | ".join(names),
                " | ".join(", ".join(texts[i]) for i in order), Status(status).name,
                tuple(map(str, task.true_atoms(new_world))), tuple(choices))
    return step, new_world, new_memory


def _disturbance_step(task: GroundTask, world: int, index: int) -> tuple[Step, int]:
    d = task.disturbances[index]
    after = d.apply(world)
    return Step(tuple(map(str, task.true_atoms(world))), StepKind.DISTURBANCE, d.label, "fired", "",
                tuple(map(str, task.true_atoms(after))), (), index), after


def _path_to(graph: ConfigGraph, node: int) -> list[int]:
    path = [node]
    while graph.node_parent[path[-1]] != NO_PARENT:
        path.append(graph.node_parent[path[-1]])
    return path[::-1]


def _replay_path(exe, task: GroundTask, graph: ConfigGraph, nodes: list[int]) -> list[Step]:
    steps = []
    for parent, child in pairwise(nodes):
        pc = parent >> 1
        if child & 1:
            step, _, _ = describe_tick(exe, task, graph.world[pc],
                                       graph.memories[graph.memory_id[pc]],
                                       graph.labels[graph.node_label[child]])
        else:
            step, _ = _disturbance_step(task, graph.world[pc], graph.node_label[child])
        steps.append(step)
    return steps


def _goal_text(task: GroundTask) -> str:
    return ", ".join(str(g) for g in task.spec.goal) or "(empty goal)"


def _terminal_violation(exe, task: GroundTask, graph: ConfigGraph, kind: str,
                        terminals: list[int], count: int) -> Violation:
    """The shortest run into one of `terminals`; `count` ticks in R end in one of them."""
    t = min(terminals, key=lambda t: graph.node_depth[graph.terminal_parent[t]])
    source = graph.terminal_parent[t]
    steps = _replay_path(exe, task, graph, _path_to(graph, source))
    c = source >> 1
    last, _, _ = describe_tick(exe, task, graph.world[c], graph.memories[graph.memory_id[c]],
                               graph.labels[graph.terminal_label[t]])
    steps.append(last)
    final = task.describe(graph.terminals[t].world)
    if kind == DEAD_END:
        why = (f"dead end: the root returned FAILURE in a recoverable state ({final}); "
               f"the goal {_goal_text(task)} can still be reached with the domain's skills")
    else:
        why = (f"false success: the root returned SUCCESS but the goal {_goal_text(task)} "
               f"does not hold in ({final})")
    return Violation(kind, count, why, tuple(steps))


def _livelock_violation(exe, task: GroundTask, graph: ConfigGraph,
                        analysis: Analysis) -> Violation:
    """The shortest run to a livelocked configuration, then its nominal continuation as a
    lasso: the ticks, every skill succeeding and no disturbance, up to the first
    configuration met twice (`loop_starts_at` is the index of the first repeated step)."""
    def depth(c: int) -> int:
        return min(d for d in (graph.node_depth[2 * c], graph.node_depth[2 * c + 1]) if d >= 0)

    c = min(analysis.livelocked, key=lambda c: (depth(c), c))
    node = min((nd for nd in (2 * c, 2 * c + 1) if graph.node_depth[nd] >= 0),
               key=lambda nd: graph.node_depth[nd])
    steps = _replay_path(exe, task, graph, _path_to(graph, node))
    prefix = len(steps)
    on_path = {c: 0}
    current = c
    while True:
        edge = analysis.nominal_edge[current]
        target = graph.tick_target[edge]
        step, _, _ = describe_tick(exe, task, graph.world[current],
                                   graph.memories[graph.memory_id[current]],
                                   graph.labels[graph.tick_label[edge]])
        steps.append(step)
        if target < 0:
            loop_starts_at = None
            ending = (f"with every skill succeeding and no disturbance, the run ends with root "
                      f"{graph.terminals[-1 - target].status.name} in a state from which the "
                      f"goal is unreachable")
            break
        if target in on_path:
            loop_starts_at = prefix + on_path[target]
            ending = (f"with every skill succeeding and no disturbance, the last "
                      f"{len(on_path) - on_path[target]} tick(s) repeat forever (from step "
                      f"{loop_starts_at + 1} on)")
            break
        on_path[target] = len(on_path)
        current = target
    why = (f"livelock: from ({task.describe(graph.world[c])}) the goal {_goal_text(task)} is "
           f"reachable with the domain's skills, but the tree's nominal run does not reach "
           f"goal-SUCCESS; {ending}; only a failure or a disturbance could end it, and a run "
           f"without them is fair")
    return Violation(LIVELOCK, len(analysis.livelocked), why, tuple(steps), loop_starts_at)
