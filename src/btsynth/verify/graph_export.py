"""The closed loop a verdict was computed on, as a GraphML file (through networkx).

Nodes are the configurations of R (`kind` "configuration": the world's true atoms, the
tree's memory, the running actions and their progress, whether it is a start, the ticks of
its nominal run to goal-SUCCESS, -1 if none) and the terminals (`kind` "terminal": root
status and final world). Tick edges carry the action(s) ticked, their outcomes, the
recorded choices and whether the tick is the nominal one (every skill succeeding);
disturbance edges name the disturbance. Violations are marked on nodes (`violation`):
"livelock" on livelocked configurations, "dead_end" / "false_success" on the terminals
that are one, and on the configurations whose tick reaches such a terminal as
"dead_end_source" / "false_success_source".
"""

from __future__ import annotations

import io

from btsynth.common import StepKind
from btsynth.errors import LimitReached
from btsynth.task.ground import GroundTask
from btsynth.verify.analysis import DEAD_END, FALSE_SUCCESS, LIVELOCK, NEVER
from btsynth.verify.verifier import ClosedLoop, describe_tick

DEFAULT_MAX_GRAPH_NODES = 20_000


def graph_nodes(loop: ClosedLoop) -> int:
    """Nodes the exported graph has: configurations and terminals."""
    return loop.graph.size + len(loop.graph.terminals)


def _memory_text(loop: ClosedLoop, c: int) -> tuple[str, str]:
    """(the memory as stored, the running actions with their progress)."""
    exe, graph = loop.exe, loop.graph
    memory = graph.memories[graph.memory_id[c]]
    running = []
    running_actions = getattr(exe, "running_actions", None)
    if running_actions is not None:
        for index in running_actions(memory):
            node = exe.actions[index].node
            name = node.name or node.kind
            running.append(f"{name} ({exe.progress(memory, index)} tick(s))")
    return repr(memory), "; ".join(running)


def closed_loop_graph(task: GroundTask, loop: ClosedLoop, max_nodes: int):
    """The closed loop as a networkx MultiDiGraph; LimitReached above `max_nodes` nodes."""
    import networkx as nx

    n_nodes = graph_nodes(loop)
    if n_nodes > max_nodes:
        raise LimitReached(f"limit reached: the closed loop has {n_nodes:,} nodes "
                           f"({loop.graph.size:,} configurations and "
                           f"{len(loop.graph.terminals):,} terminals), more than the "
                           f"{max_nodes:,} a graph file may hold; no graph written")
    graph, analysis = loop.graph, loop.analysis
    marks: dict[int, str] = {c: f"{DEAD_END}_source" for c in analysis.sources[DEAD_END]}
    marks.update((c, f"{FALSE_SUCCESS}_source") for c in analysis.sources[FALSE_SUCCESS])
    marks.update((c, str(LIVELOCK)) for c in analysis.livelocked)
    starts = set(graph.starts)
    g = nx.MultiDiGraph()
    for c in range(graph.size):
        memory, running = _memory_text(loop, c)
        g.add_node(f"c{c}", kind="configuration", world=task.describe(graph.world[c]),
                   memory=memory, running=running, start=c in starts,
                   nominal_ticks_to_goal=analysis.to_goal[c] if analysis.to_goal[c] != NEVER
                   else -1, violation=marks.get(c, ""))
    for t, terminal in enumerate(graph.terminals):
        g.add_node(f"t{t}", kind="terminal", status=terminal.status.name,
                   world=task.describe(terminal.world),
                   violation=str(analysis.terminal_kinds[t] or ""))
    for c in range(graph.size):
        memory = graph.memories[graph.memory_id[c]]
        nominal = analysis.nominal_edge[c]
        first = graph.tick_first[c]
        for e in range(first, first + graph.tick_count[c]):
            target = graph.tick_target[e]
            choices = graph.labels[graph.tick_label[e]]
            step, _, _ = describe_tick(loop.exe, task, graph.world[c], memory, choices)
            g.add_edge(f"c{c}", f"c{target}" if target >= 0 else f"t{-1 - target}",
                       kind=str(StepKind.TICK), action=step.action, outcome=step.outcome,
                       status=step.status, choices=" ".join(map(str, choices)),
                       nominal=e == nominal)
        for target, index in graph.disturbances(c):
            g.add_edge(f"c{c}", f"c{target}", kind=str(StepKind.DISTURBANCE),
                       action=task.disturbances[index].label, outcome="fired", status="",
                       choices="", nominal=False)
    return g


def closed_loop_graphml(task: GroundTask, loop: ClosedLoop, max_nodes: int) -> str:
    """GraphML text of `closed_loop_graph`."""
    import networkx as nx

    buffer = io.BytesIO()
    nx.write_graphml(closed_loop_graph(task, loop, max_nodes), buffer, encoding="utf-8")
    return buffer.getvalue().decode("utf-8")
