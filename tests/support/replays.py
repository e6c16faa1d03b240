"""Re-enacting a verifier's counterexample in a simulation engine, step by step."""

from __future__ import annotations

from btsynth.sim.btlog import world_of
from btsynth.sim.montecarlo import replay
from btsynth.task.regime import Regime
from btsynth.verify.verifier import DEAD_END, FALSE_SUCCESS, Violation, start_worlds


def _world(task, atoms) -> int:
    """`world_of`, strict: every atom a step names must be one of the task's."""
    world = world_of(task, atoms)
    assert sorted(map(str, task.true_atoms(world))) == sorted(atoms), atoms
    return world


def replay_violation(engine, task, regime: Regime, violation: Violation) -> list:
    """Replay `violation`'s counterexample in `engine`; assert it starts in a start world,
    that every step's world before and after and root status match, and that a dead end
    ends in FAILURE and a false success in SUCCESS without the goal. The replayed steps are
    returned for what a livelock must show (its callers differ there)."""
    steps = violation.counterexample
    start = _world(task, steps[0].world)
    assert start in start_worlds(task, regime)
    replayed = replay(engine, task, start, steps)
    for step, done in zip(steps, replayed, strict=True):
        assert _world(task, step.world) == done.world_before
        assert _world(task, step.world_after) == done.world_after
        assert step.status == done.status
    final = replayed[-1]
    if violation.kind == DEAD_END:
        assert final.status == "FAILURE"
    elif violation.kind == FALSE_SUCCESS:
        assert final.status == "SUCCESS" and not task.goal_holds(final.world_after)
    return replayed
