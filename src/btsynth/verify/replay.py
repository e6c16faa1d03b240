"""Re-enact a verification's counterexamples in another engine, tick by tick.

Every counterexample names, per tick, the outcome index each completing action drew, and
per disturbance which one fired. `replay_counterexamples` runs those choices through an
engine (BehaviorTree.CPP through behaviortreepy, or our own), applying the disturbances
between ticks, and checks at every step that the root status and the world state are the
ones the verifier recorded. A livelock's lasso is run once more around its loop, which must
repeat with the same statuses and worlds. The first difference is a ToolError (the engines
disagree: one of them is wrong), naming the step where it happens.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from btsynth.bt.nodes import Node, Status
from btsynth.common import StepKind
from btsynth.errors import InputError, ToolError
from btsynth.sim.btlog import world_of
from btsynth.sim.montecarlo import make_engine
from btsynth.task.ground import GroundTask
from btsynth.verify.verifier import Step, Verification, Violation

ENGINE_NAMES = {"btcpp": "BehaviorTree.CPP", "ours": "btsynth's engine"}


@dataclass(frozen=True)
class Replayed:
    """One counterexample re-enacted without a difference."""

    kind: str
    steps: int  # steps of the counterexample
    ticks: int  # of which ticks
    loop_steps: int  # steps of the loop run a second time (0: no loop)


class _Script:
    """A `draw` that returns the recorded outcome indices in order; it never raises (it may
    be called from inside the engine), it counts the draws beyond the record instead."""

    def __init__(self, choices: Sequence[int]):
        self.pending = list(choices)
        self.extra = 0

    def draw(self, weights) -> int:
        if not self.pending:
            self.extra += 1
            return 0
        return self.pending.pop(0)


def _difference(task: GroundTask, what: str, number: int, step: Step, engine: str,
                status: str, world: int) -> ToolError:
    expected = f"root {step.status or '-'}, world ({', '.join(step.world_after) or 'nothing'})"
    found = f"root {status or '-'}, world ({task.describe(world)})"
    return ToolError(f"replay in {engine}: the {what} differs at step {number} "
                     f"({step.event} {step.action or '(no action)'}): the verifier has "
                     f"{expected}, {engine} has {found}")


def _run(task: GroundTask, session, steps: Sequence[Step], first_number: int, what: str,
         engine: str) -> int:
    """Run `steps` in `session` from the world of the first one; returns the ticks run."""
    world = world_of(task, steps[0].world)
    ticks = 0
    for number, step in enumerate(steps, first_number):
        if world_of(task, step.world) != world:
            raise _difference(task, what, number, step, engine, "", world)
        if step.event == StepKind.DISTURBANCE:
            if step.disturbance is None:
                raise InputError(f"step {number} is a disturbance without an index")
            after, status = task.disturbances[step.disturbance].apply(world), ""
        else:
            script = _Script(step.choices)
            root, after, _, _ = session.tick(world, script.draw)
            if script.pending or script.extra:
                raise ToolError(f"replay in {engine}: at step {number} the engine drew "
                                f"{len(step.choices) - len(script.pending) + script.extra} "
                                f"outcome(s), the counterexample records "
                                f"{len(step.choices)}")
            status = Status(root).name
            ticks += 1
        if status != step.status or after != world_of(task, step.world_after):
            raise _difference(task, what, number, step, engine, status, after)
        world = after
    return ticks


def replay_violation(task: GroundTask, tree: Node, result: Verification,
                     violation: Violation, engine: str = "btcpp") -> Replayed:
    """Re-enact one counterexample (and a livelock's loop once more); ToolError on the first
    difference."""
    label = ENGINE_NAMES.get(engine, engine)
    what = f"{violation.kind} counterexample"
    session = make_engine(engine, tree, task, result.regime).session()
    steps = violation.counterexample
    ticks = _run(task, session, steps, 1, what, label)
    loop = violation.loop_starts_at
    lap = steps[loop:] if loop is not None else ()
    if lap:
        ticks += _run(task, session, lap, len(steps) + 1, f"{what} (its loop, once more)",
                      label)
    return Replayed(violation.kind, len(steps), ticks, len(lap))


def replay_counterexamples(task: GroundTask, tree: Node, result: Verification,
                           engine: str = "btcpp") -> tuple[Replayed, ...]:
    """Every counterexample of `result` re-enacted in `engine` ("btcpp" or "ours")."""
    if engine not in ENGINE_NAMES:
        raise InputError(f"replay engine must be one of {', '.join(ENGINE_NAMES)}; "
                         f"found {engine!r}")
    return tuple(replay_violation(task, tree, result, v, engine) for v in result.violations)


def describe_replay(replayed: Sequence[Replayed], engine: str = "btcpp") -> str:
    label = ENGINE_NAMES.get(engine, engine)
    if not replayed:
        return f"replay in {label}: no counterexample to replay (the tree converges)"
    lines = []
    for r in replayed:
        loop = f", then its loop of {r.loop_steps} step(s) once more" if r.loop_steps else ""
        lines.append(f"replay in {label}: {r.kind} counterexample, {r.steps} step(s){loop}: "
                     f"{r.ticks} tick(s), every root status and world state as verified")
    return "\n".join(lines)
