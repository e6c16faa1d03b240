"""Where a tree fails to converge: the recoverable situations robust synthesis must cover.

The verifier (`btsynth.verify.verifier`) decides convergence and shows the shortest
counterexample of each kind of violation. Counterexample-guided synthesis needs more: *every*
world state from which the tree does not converge, so that one round can cover them all. This
module explores the same closed loop (`btsynth.verify.explore`, the verifier's graph of
configurations under the same regime and start set) and sorts its configurations:

- a **dead end** is a tick whose root returns FAILURE in a recoverable world state; the world
  it ends in is where the tree has nothing to do;
- a **livelock** configuration has a recoverable world, cannot reach goal-SUCCESS by ticks,
  and cannot run into a dead end or a false success either (its trouble is its own);
- a **false success** is a tick whose root returns SUCCESS while the goal does not hold (a
  fault of the tree's shape, which covering more states cannot repair);
- **stuck** configurations are all those with a recoverable world that cannot reach
  goal-SUCCESS by ticks (the "recoverable configurations from which it does not converge").

Unrecoverable world states (the goal cannot be reached from them with the domain's skills)
are listed separately: they are never the tree's fault.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

from btsynth.bt.nodes import Node, Status
from btsynth.limits import MAX_CONFIGURATIONS
from btsynth.sim.tick import compile_tree
from btsynth.task.ground import GroundTask
from btsynth.task.regime import Regime
from btsynth.task.statespace import Recoverability
from btsynth.verify.explore import ConfigGraph, explore
from btsynth.verify.verifier import regime_space


@dataclass(frozen=True)
class Situations:
    """The world states (sorted bitsets) from which a tree does not converge, by kind."""

    dead_ends: tuple[int, ...]  # recoverable worlds in which the root returns FAILURE
    dead_end_sources: tuple[int, ...]  # worlds the ticks that end in a dead end start from
    livelocks: tuple[int, ...]  # recoverable worlds of livelocked configurations
    false_successes: tuple[int, ...]  # worlds in which the root returns SUCCESS, goal false
    unrecoverable: tuple[int, ...]  # worlds met where the goal is out of reach
    stuck_configurations: int  # recoverable configurations that cannot reach goal-SUCCESS
    configurations: int  # configurations explored

    @property
    def to_cover(self) -> tuple[int, ...]:
        """The world states a synthesis round should give the tree something to do in: where
        the root fails, where the ticks that fail start (an action may complete and the tree
        fail in the same tick: acting differently there avoids it), and livelocks."""
        return tuple(sorted(set(self.dead_ends) | set(self.dead_end_sources)
                            | set(self.livelocks)))

    @property
    def clean(self) -> bool:
        return not (self.dead_ends or self.livelocks or self.false_successes)


def _tick_predecessors(graph: ConfigGraph) -> list[list[int]]:
    preds: list[list[int]] = [[] for _ in range(graph.size)]
    for c in range(graph.size):
        for target, _ in graph.ticks(c):
            if target >= 0:
                preds[target].append(c)
    return preds


def _backward(seeds: set[int], preds: list[list[int]]) -> set[int]:
    marked = set(seeds)
    queue = deque(sorted(seeds))
    while queue:
        for p in preds[queue.popleft()]:
            if p not in marked:
                marked.add(p)
                queue.append(p)
    return marked


def _terminal_sources(task: GroundTask, graph: ConfigGraph, recoverable: Recoverability):
    """Per kind ("goal", "dead_end", "false_success"): (configurations ticking into such a
    terminal, the worlds of those terminals)."""
    sources: dict[str, set[int]] = {"goal": set(), "dead_end": set(), "false_success": set()}
    worlds: dict[str, set[int]] = {"goal": set(), "dead_end": set(), "false_success": set()}
    for c in range(graph.size):
        for target, _ in graph.ticks(c):
            if target >= 0:
                continue
            terminal = graph.terminals[-1 - target]
            if terminal.status == Status.SUCCESS:
                kind = "goal" if task.goal_holds(terminal.world) else "false_success"
            elif terminal.world in recoverable:
                kind = "dead_end"
            else:
                continue  # FAILURE where the goal is out of reach: not the tree's fault
            sources[kind].add(c)
            worlds[kind].add(terminal.world)
    return sources, worlds


def find_situations(task: GroundTask, tree: Node, regime: Regime,
                    max_configurations: int = MAX_CONFIGURATIONS,
                    deadline: float | None = None) -> Situations:
    """Every recoverable situation of the closed loop from which `tree` does not converge.
    LimitReached at `deadline` (time.monotonic())."""
    exe = compile_tree(tree, task, regime.failures, deadline=deadline)
    if regime.start == "all":
        space = regime_space(task, regime, max_configurations, deadline)
        recoverable = Recoverability(task, space, deadline=deadline)
        starts = space.states
    else:
        recoverable = Recoverability(task, deadline=deadline)
        starts = (task.initial,)
    graph = explore(exe, task, starts, regime.with_disturbances, max_configurations,
                    deadline)
    sources, terminal_worlds = _terminal_sources(task, graph, recoverable)
    preds = _tick_predecessors(graph)
    good = _backward(sources["goal"], preds)
    doomed = _backward(sources["dead_end"] | sources["false_success"], preds)
    blocked = [c for c in range(graph.size) if c not in good]
    stuck = [c for c in blocked if graph.world[c] in recoverable]
    livelocked = {graph.world[c] for c in stuck if c not in doomed}
    failed_worlds = {t.world for t in graph.terminals if t.status == Status.FAILURE}
    unrecoverable = {graph.world[c] for c in blocked} | failed_worlds
    return Situations(
        dead_ends=tuple(sorted(terminal_worlds["dead_end"])),
        dead_end_sources=tuple(sorted({graph.world[c] for c in sources["dead_end"]
                                       if graph.world[c] in recoverable})),
        livelocks=tuple(sorted(livelocked)),
        false_successes=tuple(sorted(terminal_worlds["false_success"])),
        unrecoverable=tuple(sorted(w for w in unrecoverable if w not in recoverable)),
        stuck_configurations=len(stuck), configurations=graph.size)
