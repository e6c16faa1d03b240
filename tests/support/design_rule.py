"""The convergence rule of docs/design.md, read off the explicit configuration graph.

An independent oracle for the verifier engines, written for clarity (small cases only):
- dead end: a tick in R returns root FAILURE in a recoverable world;
- false success: a tick in R returns root SUCCESS while the goal is false;
- livelock: a configuration of R with a recoverable world whose nominal continuation
  (every completing action takes outcome 0, no disturbance) never reaches goal-SUCCESS;
- region of attraction: start worlds whose start configuration converges nominally and
  from whose start node (next event: a tick) no violating configuration is reachable.

Also `random_case(seed)`: a random small task (6 atoms, skills with durations, failures
and disturbances) with a random tree over it, for agreement tests.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

from btsynth.bt import randtree
from btsynth.bt.nodes import Node, Status
from btsynth.task.ground import GroundTask
from btsynth.task.regime import Regime
from btsynth.task.statespace import Recoverability
from btsynth.verify.explore import UNSEEN, explore
from btsynth.verify.verifier import start_worlds
from tests.support.random_tasks import N_ATOMS, random_task


@dataclass(frozen=True)
class Expected:
    converges: bool
    kinds: tuple[str, ...]  # violation kinds, in the engines' order
    region_of_attraction: int
    states_considered: int
    configurations: int
    world_states: int
    tick_edges: int
    dead_end_length: int | None  # shortest counterexample, in steps
    false_success_length: int | None
    livelock_lengths: frozenset[int]  # the lengths a shortest livelock run may have
    worst_case_ticks: int | None  # the longest nominal continuation in R (if it converges)


def expected(exe, task: GroundTask, regime: Regime) -> Expected:
    starts = start_worlds(task, regime)
    graph = explore(exe, task, starts, regime.with_disturbances, 10 ** 7)
    rec = Recoverability(task)
    n = graph.size
    terminals = graph.terminals
    nominal: list[int | None] = [None] * n  # tick target (>= 0) or terminal (-1 - t)
    dead, false_success = [False] * n, [False] * n
    for c in range(n):
        for target, label in graph.ticks(c):
            if not any(graph.labels[label]):
                nominal[c] = target
            if target < 0:
                status, world = terminals[-1 - target]
                if status == Status.FAILURE and rec.recoverable(world):
                    dead[c] = True
                if status == Status.SUCCESS and not task.goal_holds(world):
                    false_success[c] = True
    goal_ticks = [t is not None and t < 0 and terminals[-1 - t].status == Status.SUCCESS
                  and task.goal_holds(terminals[-1 - t].world) for t in nominal]
    distance = _nominal_distance(nominal, goal_ticks)
    livelocked = [distance[c] is None and rec.recoverable(graph.world[c]) for c in range(n)]
    bad = [dead[c] or false_success[c] or livelocked[c] for c in range(n)]
    reaches_bad = _nodes_reaching(graph, bad)
    region = {graph.world[s] for s in graph.starts
              if distance[s] is not None and not reaches_bad[2 * s]}
    kinds = tuple(k for k, flags in (("dead_end", dead), ("false_success", false_success),
                                     ("livelock", livelocked)) if any(flags))
    converges = not kinds
    return Expected(
        converges, kinds, len(region), len(set(starts)), n, len(set(graph.world)),
        len(graph.tick_target), _shortest(graph, dead), _shortest(graph, false_success),
        _livelock_lengths(graph, livelocked, nominal),
        max((d for d in distance if d is not None), default=None) if converges else None)


def _nominal_distance(nominal: list[int | None], goal_ticks: list[bool]) -> list[int | None]:
    """Nominal ticks from each configuration to goal-SUCCESS (None: never)."""
    n = len(nominal)
    distance: list[int | None] = [None] * n
    done = [False] * n
    for c in range(n):
        path = []
        current = c
        while current >= 0 and not done[current] and current not in path:
            path.append(current)
            t = nominal[current]
            current = t if t is not None and t >= 0 else -1
        for p in reversed(path):
            t = nominal[p]
            if goal_ticks[p]:
                distance[p] = 1
            elif t is not None and t >= 0 and distance[t] is not None:
                distance[p] = distance[t] + 1
            done[p] = True
    return distance


def _nodes_reaching(graph, bad: list[bool]) -> list[bool]:
    """Per node 2c + flag: a bad configuration is reachable from it (backwards from the
    nodes of bad configurations over the reversed node edges)."""
    n = graph.size
    predecessors: list[list[int]] = [[] for _ in range(2 * n)]
    for c in range(n):
        for flag in (0, 1):
            for t, _ in graph.ticks(c):
                if t >= 0:
                    predecessors[2 * t + 1].append(2 * c + flag)
        for t, _ in graph.disturbances(c):
            predecessors[2 * t].append(2 * c + 1)
    marked = [bad[node >> 1] for node in range(2 * n)]
    stack = [node for node in range(2 * n) if marked[node]]
    while stack:
        for p in predecessors[stack.pop()]:
            if not marked[p]:
                marked[p] = True
                stack.append(p)
    return marked


def _depth(graph, c: int) -> int | None:
    depths = [graph.node_depth[node] for node in (2 * c, 2 * c + 1)
              if graph.node_parent[node] != UNSEEN]
    return min(depths) if depths else None


def _shortest(graph, flags: list[bool]) -> int | None:
    depths = [_depth(graph, c) for c in range(graph.size) if flags[c]]
    return min(depths) + 1 if depths else None


def _livelock_lengths(graph, livelocked: list[bool], nominal) -> frozenset[int]:
    depths = {c: _depth(graph, c) for c in range(graph.size) if livelocked[c]}
    if not depths:
        return frozenset()
    least = min(depths.values())
    lengths = set()
    for c, d in depths.items():
        if d != least:
            continue
        on_path, current, ticks = {c}, c, 0
        while ticks < 200:
            ticks += 1
            t = nominal[current]
            if t is None or t < 0 or t in on_path:
                break
            on_path.add(t)
            current = t
        lengths.add(d + ticks)
    return frozenset(lengths)


# ---------------------------------------------------------------- random small cases


def random_case(seed: int) -> tuple[GroundTask, Node, Regime]:
    """A random task, a random tree over it (every node kind), and a regime."""
    rng = random.Random(seed)
    task = random_task(rng)
    tree = randtree.world_leaves(randtree.random_tree(rng, 3 + seed % 14), rng, N_ATOMS)
    regime = Regime(("init", "all")[seed % 2], ("none", "declared", "any")[seed % 3],
                    ("none", "declared")[seed // 2 % 2])
    return task, tree, regime
