"""Good-weather runs of a tree in a simulation engine (ours or BehaviorTree.CPP itself)."""

from __future__ import annotations

import random

from btsynth.sim.montecarlo import Probabilities, make_engine, run_once
from btsynth.task.ground import GroundTask
from btsynth.task.regime import Regime

GOOD_WEATHER = Regime("init", "none", "none")


def nominal_run(engine: str, tree, task: GroundTask, max_ticks: int = 10_000):
    """(outcome, cost): how the run from the initial state ends when every skill succeeds
    and nothing disturbs the world, and the cost of the skills that completed."""
    session_engine = make_engine(engine, tree, task, GOOD_WEATHER)
    result = run_once(session_engine, task, GOOD_WEATHER, random.Random(0), Probabilities(),
                      max_ticks, 0, task.initial, trace=True)
    costs = {skill.name: skill.cost for skill in task.skills}
    total = 0.0
    for record in result.trace:
        for event in record.events:
            label, _, outcome = event.rpartition(": ")
            if outcome == "success":
                total += costs[label]
    return result.outcome, total
