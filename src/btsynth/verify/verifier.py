"""The convergence verifier (docs/design.md §6): every run, every outcome, every disturbance.

`verify(task, tree, regime)` explores R, the configurations reachable from the start
configurations (`explore.py`), and decides:

- a tick whose root status is FAILURE in a recoverable world state is a **dead end**;
- a tick whose root status is SUCCESS while the goal is false is a **false success**;
- a configuration with a recoverable world from which no run of ticks alone reaches
  goal-SUCCESS, and which cannot run into one of the two above either, is a **livelock**.

The tree converges when there is none of them. Each violation comes with the shortest run
from a start configuration that shows it (re-enacted tick by tick with the recorded choices,
so every step says which action was ticked and with which outcome).

Speed (blocksworld with 7 blocks from all states: 90,278 configurations in about 0.7 s of
CPU, some 125,000 configurations a second): the state space (`statespace.py`) takes about a
third, the search about two fifths, the analysis below the rest. The search ticks the tree
for only 2-3% of the configurations: the other ones reuse a memoised tick (`explore.py`).
The analysis works on plain lists (cheaper to index than the graph's compact arrays), and
the garbage collector is paused while the graph is built (it would find nothing to free).
Memory: 160-225 bytes per configuration kept, 325-390 at the peak (`explore.py`).
"""

from __future__ import annotations

import gc
import time
from array import array
from contextlib import contextmanager
from dataclasses import dataclass
from itertools import accumulate, pairwise

from btsynth.bt.nodes import Node, Status
from btsynth.common import EVENTS, Verdict, ViolationKind
from btsynth.limits import MAX_CONFIGURATIONS
from btsynth.progress import Progress
from btsynth.sim.tick import compile_tree
from btsynth.task.ground import GroundTask
from btsynth.task.regime import Regime
from btsynth.task.statespace import Recoverability, StateSpace, reachable_states, state_space
from btsynth.verify.explore import NO_PARENT, UNSEEN, ConfigGraph, explore, replay_choices

CONVERGES, DOES_NOT_CONVERGE = Verdict.CONVERGES, Verdict.DOES_NOT_CONVERGE
DEAD_END, FALSE_SUCCESS, LIVELOCK = (ViolationKind.DEAD_END, ViolationKind.FALSE_SUCCESS,
                                     ViolationKind.LIVELOCK)
_LASSO_LIMIT = 200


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

    def to_json(self) -> dict:
        return {"kind": self.kind, "count": self.count, "explanation": self.explanation,
                "counterexample": [s.to_json() for s in self.counterexample]}


@dataclass(frozen=True)
class Verification:
    verdict: Verdict
    regime: Regime
    configurations: int
    world_states: int  # distinct world states in R
    region_of_attraction: int  # start world states from which the tree converges
    states_considered: int  # start world states
    # the most ticks any configuration of R needs to reach goal-SUCCESS (so: after the last
    # disturbance); None when the tick graph on R has a cycle (unbounded, fair) or the tree
    # does not converge
    worst_case_ticks: int | None
    seconds: float
    violations: tuple[Violation, ...]
    counterexample: tuple[Step, ...]  # the shortest of the violations' counterexamples
    unrecoverable_states: int  # world states met in R from which the goal is unreachable
    unrecoverable_examples: tuple[str, ...] = ()
    tick_edges: int = 0
    acyclic: bool | None = None  # tick graph on R acyclic; None: not computed (no convergence)

    @property
    def converges(self) -> bool:
        return self.verdict == CONVERGES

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
                "unrecoverable_states": self.unrecoverable_states,
                "unrecoverable_examples": list(self.unrecoverable_examples),
                "violations": [v.to_json() for v in self.violations],
                "counterexample": [s.to_json() for s in self.counterexample]}


def start_worlds(task: GroundTask, regime: Regime) -> tuple[int, ...]:
    if regime.start == "init":
        return (task.initial,)
    return reachable_states(task, regime.failures, regime.with_disturbances)


def regime_space(task: GroundTask, regime: Regime, max_states: int | None = None,
                 deadline: float | None = None) -> StateSpace:
    """Every world state the closed loop can see under `regime`, and which are recoverable."""
    return state_space(task, regime.failures, regime.with_disturbances, None, max_states,
                       deadline)


def verify(task: GroundTask, tree: Node, regime: Regime = Regime(),
           max_configurations: int = MAX_CONFIGURATIONS,
           source: str | None = None, timeout: float | None = None,
           progress: Progress | None = None) -> Verification:
    """Prove that `tree` converges in `task` under `regime`, or find the shortest violation.

    `source` names the tree file in error messages. LimitReached when R has more than
    `max_configurations` configurations, or after `timeout` seconds (no verdict is claimed).
    `progress` hears how many configurations a large search has explored so far.
    """
    began = time.perf_counter()
    deadline = None if timeout is None else time.monotonic() + timeout
    exe = compile_tree(tree, task, regime.failures, source, deadline=deadline)
    left = None if deadline is None else deadline - time.monotonic()
    return verify_executable(exe, task, regime, max_configurations, began, left, progress)


def verify_executable(exe, task: GroundTask, regime: Regime = Regime(),
                      max_configurations: int = MAX_CONFIGURATIONS,
                      began: float | None = None,
                      timeout: float | None = None,
                      progress: Progress | None = None) -> Verification:
    """`verify` for an already compiled tree (anything with the `compile_tree` interface).

    Every start world state needs a configuration of its own, so `max_configurations` also
    bounds the world states `--from all` enumerates, and each recoverability search."""
    began = time.perf_counter() if began is None else began
    deadline = None if timeout is None else time.monotonic() + timeout
    with _collector_paused():
        if regime.start == "all":
            space = regime_space(task, regime, max_configurations, deadline)
            starts = space.states
            recoverability = Recoverability(task, space, max_configurations, deadline)
        else:
            starts, recoverability = (task.initial,), Recoverability(task, None,
                                                                     max_configurations,
                                                                     deadline)
        graph = explore(exe, task, starts, regime.with_disturbances, max_configurations,
                        deadline, progress)
        result = _analyse(exe, task, regime, graph, recoverability)
    seconds = time.perf_counter() - began
    return Verification(seconds=seconds, **result)


@contextmanager
def _collector_paused():
    """Pause Python's cyclic garbage collector while the search builds its graph.

    The search allocates millions of small objects and frees none of them until it ends,
    so the collector's passes find nothing to collect and only cost time (10-15% of a
    verification on blocksworld with 7 blocks). The graph holds no reference cycles; the
    collector is switched back on (if it was on) however the search ends."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


# ---------------------------------------------------------------- analysis


def _reverse(n: int, first_array: array, count_array: array, target_array: array
             ) -> tuple[list, list]:
    """Predecessor lists in CSR form for the configuration-to-configuration edges: the
    predecessors of c are preds[offsets[c]:offsets[c + 1]]. (Plain lists: element access
    is cheaper than on the graph's compact arrays, and these live only for the analysis.)"""
    first, count, target = first_array.tolist(), count_array.tolist(), target_array.tolist()
    degree = [0] * (n + 1)
    for t in target:
        if t >= 0:
            degree[t + 1] += 1
    offsets = list(accumulate(degree))
    fill = offsets[:]
    preds = [0] * offsets[n]
    for c in range(n):
        f = first[c]
        for t in target[f:f + count[c]]:
            if t >= 0:
                preds[fill[t]] = c
                fill[t] += 1
    return offsets, preds


def _backward(seeds, offsets: list, preds: list, n: int) -> bytearray:
    marked = bytearray(n)
    stack = []
    for c in seeds:
        if not marked[c]:
            marked[c] = 1
            stack.append(c)
    while stack:  # any order: only the marked set matters
        c = stack.pop()
        for p in preds[offsets[c]:offsets[c + 1]]:
            if not marked[p]:
                marked[p] = 1
                stack.append(p)
    return marked


def _recoverable_worlds(rec: Recoverability, worlds) -> dict[int, bool]:
    """Recoverability of each distinct world of `worlds`, asked once per world."""
    return rec.of(worlds)


def _classify_terminals(task: GroundTask, graph: ConfigGraph,
                        known: dict[int, bool]) -> list[str | None]:
    """DEAD_END, FALSE_SUCCESS or None per terminal; `known` holds the recoverability of
    every world where the root returns FAILURE."""
    kinds: list[str | None] = []
    success, goal_holds = Status.SUCCESS, task.goal_holds
    for status, world in graph.terminals:
        if status == success:
            kinds.append(None if goal_holds(world) else FALSE_SUCCESS)
        else:
            kinds.append(DEAD_END if known[world] else None)
    return kinds


@dataclass(frozen=True)
class _TickFacts:
    """What the tick edges of R say, before any counterexample is built."""

    recoverable: dict[int, bool]  # world -> recoverable, for the worlds asked so far
    terminal_kinds: tuple[str | None, ...]  # per terminal: DEAD_END, FALSE_SUCCESS or None
    goal_terminals: frozenset[int]
    sources: dict  # DEAD_END / FALSE_SUCCESS -> configurations with a tick into such a terminal
    offsets: list  # reverse tick edges (CSR)
    preds: list
    good: bytearray  # c -> goal-SUCCESS reachable by ticks
    doomed: bytearray  # c -> a dead end or false success reachable by ticks


def _tick_facts(task: GroundTask, graph: ConfigGraph, rec: Recoverability) -> _TickFacts:
    n = graph.size
    known = _recoverable_worlds(rec, (t.world for t in graph.terminals
                                      if t.status == Status.FAILURE))
    kinds = _classify_terminals(task, graph, known)
    goal_terminals = frozenset(t for t, term in enumerate(graph.terminals)
                               if term.status == Status.SUCCESS and kinds[t] is None)
    goal_sources: list[int] = []
    sources: dict[str, list[int]] = {DEAD_END: [], FALSE_SUCCESS: []}
    tick_target = graph.tick_target.tolist()
    tick_first, tick_count = graph.tick_first.tolist(), graph.tick_count.tolist()
    for c in range(n):
        f = tick_first[c]
        for t in tick_target[f:f + tick_count[c]]:
            if t < 0:
                t = -1 - t
                if t in goal_terminals:
                    goal_sources.append(c)
                elif kinds[t] is not None:
                    sources[kinds[t]].append(c)
    offsets, preds = _reverse(n, graph.tick_first, graph.tick_count, graph.tick_target)
    good = _backward(goal_sources, offsets, preds, n)
    doomed = _backward(sources[DEAD_END] + sources[FALSE_SUCCESS], offsets, preds, n)
    return _TickFacts(known, tuple(kinds), goal_terminals, sources, offsets, preds, good,
                      doomed)


def _violations(exe, task: GroundTask, graph: ConfigGraph, facts: _TickFacts,
                livelocked: list[int]) -> tuple[Violation, ...]:
    violations = []
    for kind in (DEAD_END, FALSE_SUCCESS):
        terminals = [t for t, k in enumerate(facts.terminal_kinds) if k == kind]
        if terminals:
            violations.append(_terminal_violation(exe, task, graph, kind, terminals,
                                                  len(facts.sources[kind])))
    if livelocked:
        violations.append(_livelock_violation(exe, task, graph, livelocked))
    return tuple(violations)


def _analyse(exe, task: GroundTask, regime: Regime, graph: ConfigGraph,
             rec: Recoverability) -> dict:
    """Verdict and figures. Recoverability is only asked of the world states where it
    matters: where the root fails, and where goal-SUCCESS is out of reach by ticks (a
    configuration that reaches goal-SUCCESS is in a state the goal is reachable from)."""
    facts = _tick_facts(task, graph, rec)
    worlds, good = graph.world, facts.good
    blocked = [c for c in range(graph.size) if not good[c]]
    known = facts.recoverable
    known.update(_recoverable_worlds(rec, {worlds[c] for c in blocked} - known.keys()))
    stuck = [c for c in blocked if known[worlds[c]]]
    livelocked = [c for c in stuck if not facts.doomed[c]]
    violations = _violations(exe, task, graph, facts, livelocked)
    bad = set(facts.sources[DEAD_END]) | set(facts.sources[FALSE_SUCCESS]) | set(stuck)
    region_worlds = _region(graph, bad, good, facts.offsets, facts.preds)
    acyclic, longest = (None, None) if violations else \
        _longest_ticks(graph, facts.goal_terminals, facts.offsets, facts.preds)
    unrecoverable = sorted(w for w, recoverable in known.items() if not recoverable)
    return dict(
        verdict=DOES_NOT_CONVERGE if violations else CONVERGES, regime=regime,
        configurations=graph.size, world_states=len(set(worlds)),
        region_of_attraction=len(region_worlds),
        states_considered=len({worlds[c] for c in graph.starts}),
        worst_case_ticks=longest if acyclic else None,
        violations=violations,
        counterexample=min((v.counterexample for v in violations), key=len, default=()),
        unrecoverable_states=len(unrecoverable),
        unrecoverable_examples=tuple(task.describe(w) for w in unrecoverable[:5]),
        tick_edges=len(graph.tick_target), acyclic=acyclic)


def _region(graph: ConfigGraph, bad: set[int], good: bytearray, offsets: list,
            preds: list) -> set[int]:
    """Start worlds whose start configuration reaches goal-SUCCESS by ticks and cannot
    reach a bad configuration by any run."""
    marked = (_bad_starts_by_node if graph.dist_target else _bad_starts_by_config)(
        graph, bad, offsets, preds)
    worlds = graph.world
    bad_start_worlds = {worlds[c] for c in graph.starts if marked[c]}
    return {worlds[c] for c in graph.starts if good[c] and worlds[c] not in bad_start_worlds}


def _bad_starts_by_config(graph: ConfigGraph, bad: set[int], offsets: list,
                          preds: list) -> bytearray:
    """c -> a bad configuration is reachable from c; exact when there are no
    disturbances, as both nodes of a configuration then have the same (tick) edges."""
    return _backward(bad, offsets, preds, graph.size)


def _bad_starts_by_node(graph: ConfigGraph, bad: set[int], offsets: list,
                        preds: list) -> bytearray:
    """c -> a bad configuration is reachable from node (c, flag 0), searching the nodes
    backwards: a tick-reached node from either node of its tick predecessors, a
    disturbance-reached node from the tick-reached node of its predecessor."""
    n = graph.size
    dist_offsets, dist_preds = _reverse(n, graph.dist_first, graph.dist_count, graph.dist_target)
    seen = graph.node_parent.tolist()
    marked = bytearray(2 * n)
    stack = []
    for c in bad:
        for node in (2 * c, 2 * c + 1):
            if seen[node] != UNSEEN:
                marked[node] = 1
                stack.append(node)
    while stack:  # any order: only the marked set matters
        node = stack.pop()
        c = node >> 1
        if node & 1:
            for p in preds[offsets[c]:offsets[c + 1]]:
                for q in (2 * p, 2 * p + 1):
                    if not marked[q] and seen[q] != UNSEEN:
                        marked[q] = 1
                        stack.append(q)
        else:
            for p in dist_preds[dist_offsets[c]:dist_offsets[c + 1]]:
                q = 2 * p + 1
                if not marked[q] and seen[q] != UNSEEN:
                    marked[q] = 1
                    stack.append(q)
    return marked[0::2]


def _longest_ticks(graph: ConfigGraph, goal_terminals: frozenset[int], offsets: list,
                   preds: list) -> tuple[bool, int | None]:
    """(acyclic?, the most ticks any configuration of R needs to reach goal-SUCCESS)."""
    n = graph.size
    first, count = graph.tick_first.tolist(), graph.tick_count.tolist()
    target = graph.tick_target.tolist()
    out_degree = [sum(1 for t in target[first[c]:first[c] + count[c]] if t >= 0)
                  for c in range(n)]
    order = [c for c in range(n) if out_degree[c] == 0]
    longest: list[int | None] = [None] * n
    i = 0
    while i < len(order):  # Kahn's algorithm backwards: sinks first
        c = order[i]
        i += 1
        best = None
        for t in target[first[c]:first[c] + count[c]]:
            if t >= 0:
                value = None if longest[t] is None else longest[t] + 1
            else:
                value = 1 if -1 - t in goal_terminals else None
            if value is not None and (best is None or value > best):
                best = value
        longest[c] = best
        for p in preds[offsets[c]:offsets[c + 1]]:
            out_degree[p] -= 1
            if out_degree[p] == 0:
                order.append(p)
    if len(order) < n:
        return False, None
    values = [v for v in longest if v is not None]
    return True, max(values) if values else None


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
        if event[0] == "complete":
            texts[index].append(exe.actions[index].outcomes[event[2]])
        else:
            texts[index].append(_EVENT_TEXT.get(event[0], event[0]))
    names = [_action_name(exe.actions[i]) for i in order]
    step = Step(tuple(map(str, task.true_atoms(world))), "tick", " | ".join(names),
                " | ".join(", ".join(texts[i]) for i in order), Status(status).name,
                tuple(map(str, task.true_atoms(new_world))), tuple(choices))
    return step, new_world, new_memory


def _disturbance_step(task: GroundTask, world: int, index: int) -> tuple[Step, int]:
    d = task.disturbances[index]
    after = d.apply(world)
    return Step(tuple(map(str, task.true_atoms(world))), "disturbance", d.label, "fired", "",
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
                        livelocked: list[int]) -> Violation:
    def depth(c: int) -> int:
        ds = [graph.node_depth[node] for node in (2 * c, 2 * c + 1) if graph.node_depth[node] >= 0]
        return min(ds)

    c = min(livelocked, key=lambda c: (depth(c), c))
    node = min((nd for nd in (2 * c, 2 * c + 1) if graph.node_depth[nd] >= 0),
               key=lambda nd: graph.node_depth[nd])
    steps = _replay_path(exe, task, graph, _path_to(graph, node))
    on_path = {c: 0}
    current = c
    ending = "it cannot progress further"
    for _ in range(_LASSO_LIMIT):
        edges = list(graph.ticks(current))
        back = [(t, lab) for t, lab in edges if t >= 0 and t in on_path]
        forward = [(t, lab) for t, lab in edges if t >= 0 and t not in on_path]
        terminal = [(t, lab) for t, lab in edges if t < 0]
        target, label = (back or forward or terminal)[0]
        step, _, _ = describe_tick(exe, task, graph.world[current],
                                   graph.memories[graph.memory_id[current]], graph.labels[label])
        steps.append(step)
        if target < 0:
            ending = (f"the run ends with root {graph.terminals[-1 - target].status.name} in a "
                      f"state from which the goal is unreachable")
            break
        if target in on_path:
            ending = f"the last {len(on_path) - on_path[target]} tick(s) repeat forever"
            break
        on_path[target] = len(on_path)
        current = target
    else:
        ending = f"the run continues for more than {_LASSO_LIMIT} ticks without reaching the goal"
    why = (f"livelock: from ({task.describe(graph.world[c])}) the goal {_goal_text(task)} is "
           f"reachable with the domain's skills, but no run of ticks reaches goal-SUCCESS; "
           f"{ending}")
    return Violation(LIVELOCK, len(livelocked), why, tuple(steps))
