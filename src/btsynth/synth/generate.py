"""Tree synthesis front door: `generate(task, request)` runs the requested method.

The methods are looked up by name in `btsynth.registry.METHODS` (backward chaining,
`synth/backchain/`; the planner method, `synth/planner/`), so only the method asked for is
imported. `request.robust` wraps the method in counterexample-guided robust synthesis
(`synth/robust/`): verify, cover what does not converge, repeat (docs/design.md §4.3).
"""

from __future__ import annotations

import time
from collections.abc import Callable

from btsynth import registry
from btsynth.bt.nodes import depth, size
from btsynth.synth.backchain.contingency import never_triggered
from btsynth.synth.request import Request
from btsynth.synth.result import Synthesis, within_size
from btsynth.task.ground import GroundTask

__all__ = ["Request", "generate", "notes", "summary"]


def generate(task: GroundTask, request: Request = Request(),
             progress: Callable[[str], None] | None = None) -> Synthesis:
    """Synthesize a tree for the task with the requested method.

    With `request.robust`, each round's line goes to `progress` as it happens, and the
    closing lines (what was proven, unrecoverable states met) are the result's `report`.
    `request.timeout` counts from this call: importing the method draws on it."""
    began = time.monotonic()
    method = registry.load(registry.METHODS, request.method, "method")
    if request.robust:  # imported here: a command that asks for no robust tree needs none of it
        from btsynth.synth.robust.loop import describe_result, describe_round, synthesize_robust

        def on_round(r) -> None:
            if progress is not None:
                progress(describe_round(task, r))

        robust = synthesize_robust(task, request.drawn_since(began), on_round=on_round,
                                   max_configurations=request.max_configurations)
        return robust.synthesis.with_report(describe_result(task, robust))
    result = method(task, request.drawn_since(began))
    within_size(result.tree, request.max_nodes)
    return result


def notes(task: GroundTask) -> tuple[str, ...]:
    """What a user should know about a tree synthesized for `task`, beyond its summary."""
    return tuple(f"contingency '{name}' never triggers (its condition can never hold): the "
                 f"tree has no branch for it" for name in never_triggered(task))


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
