"""The one way a counterexample is written: each step of the run as text (`btsynth verify`
and the CI gate `btsynth check` both print it this way)."""

from __future__ import annotations

from btsynth.verify.verifier import Step


def step_text(number: int, step: Step) -> str:
    """Step `number` of a counterexample run: the world it starts in, then the disturbance
    that fires or the tick (each ticked action with its outcome, and the root's status)."""
    world = ", ".join(step.world) or "(nothing true)"
    if step.event == "disturbance":
        return f"  {number:>3}. [{world}]\n       disturbance {step.action}"
    pairs = zip(step.action.split(" | "), step.outcome.split(" | "), strict=True)
    what = "; ".join(f"{a}: {o}" for a, o in pairs) if step.action else "no action ticked"
    return f"  {number:>3}. [{world}]\n       tick: {what} -> root {step.status}"


def run_text(steps: tuple[Step, ...]) -> list[str]:
    """Every step of a counterexample run, numbered from 1."""
    return [step_text(number, step) for number, step in enumerate(steps, 1)]
