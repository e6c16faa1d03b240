"""The one way a counterexample is written: each step of the run as text (`btsynth verify`
and the CI gate `btsynth check` both print it this way)."""

from __future__ import annotations

from btsynth.common import StepKind
from btsynth.verify.verifier import Step


def step_text(number: int, step: Step) -> str:
    """Step `number` of a counterexample run: the world it starts in, then the disturbance
    that fires or the tick (each ticked action with its outcome, and the root's status)."""
    world = ", ".join(step.world) or "(nothing true)"
    if step.event == StepKind.DISTURBANCE:
        return f"  {number:>3}. [{world}]\n       disturbance {step.action}"
    pairs = zip(step.action.split(" | "), step.outcome.split(" | "), strict=True)
    what = "; ".join(f"{a}: {o}" for a, o in pairs) if step.action else "no action ticked"
    return f"  {number:>3}. [{world}]\n       tick: {what} -> root {step.status}"


def loop_text(steps: tuple[Step, ...], loop_starts_at: int) -> str:
    """The line that marks where a livelock's lasso starts to repeat."""
    return (f"  -- loop: steps {loop_starts_at + 1}-{len(steps)} repeat forever; every skill "
            f"succeeded, no disturbance fired --")


def run_text(steps: tuple[Step, ...], loop_starts_at: int | None = None) -> list[str]:
    """Every step of a counterexample run, numbered from 1; a livelock's lasso has its loop
    marked before step `loop_starts_at` + 1."""
    lines = []
    for index, step in enumerate(steps):
        if index == loop_starts_at:
            lines.append(loop_text(steps, loop_starts_at))
        lines.append(step_text(index + 1, step))
    return lines
