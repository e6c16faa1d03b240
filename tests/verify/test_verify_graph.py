"""The configuration graph on hand-made executables: exact semantics of disturbances,
outcome enumeration and the region of attraction, independent of any real tree."""

from __future__ import annotations

import pytest

from btsynth.bt.nodes import Status
from btsynth.domain.model import Atom, Spec
from btsynth.task.ground import GroundDisturbance, GroundSkill, GroundTask
from btsynth.task.regime import Regime
from btsynth.verify.explore import explore, tick_outcomes
from btsynth.verify.verifier import CONVERGES, FALSE_SUCCESS, verify_executable

X0, X1 = 1, 2


def fake_task(disturbances=(), skills=(), goal_pos=0, goal_neg=X1) -> GroundTask:
    spec = Spec("fake", "fake.yaml", (), (), (), (), (), ())
    return GroundTask(spec, (Atom("x0"), Atom("x1")), frozenset(), 0, goal_pos, goal_neg,
                      tuple(skills), tuple(disturbances))


class TwoTicks:
    """RUNNING on the first tick, SUCCESS on the second, whatever the world."""

    initial_memory = 0
    actions = ()

    def tick(self, world, memory, choose, log=None):
        return (Status.RUNNING, world, 1) if memory == 0 else (Status.SUCCESS, world, 0)

    def running_actions(self, memory):
        return ()


SET_X0 = GroundDisturbance("set_x0", (), 0, X0, X0, 0)
SET_X1_AFTER_X0 = GroundDisturbance("set_x1", (), X0, X1, X1, 0)


def test_at_most_one_disturbance_between_two_ticks():
    # x1 (which falsifies the goal) needs two disturbances in a row: impossible.
    task = fake_task((SET_X0, SET_X1_AFTER_X0))
    result = verify_executable(TwoTicks(), task, Regime("init", "none", "declared"))
    assert result.verdict == CONVERGES
    assert result.world_states == 2  # {} and {x0}


def test_a_second_disturbance_after_a_tick_is_possible():
    class ThreeTicks(TwoTicks):
        def tick(self, world, memory, choose, log=None):
            if memory < 2:
                return Status.RUNNING, world, memory + 1
            return Status.SUCCESS, world, 0

    task = fake_task((SET_X0, SET_X1_AFTER_X0))
    result = verify_executable(ThreeTicks(), task, Regime("init", "none", "declared"))
    assert [v.kind for v in result.violations] == [FALSE_SUCCESS]
    assert [s.event for s in result.counterexample] == ["tick", "disturbance", "tick",
                                                        "disturbance", "tick"]


def test_no_disturbance_before_the_first_tick():
    task = fake_task((SET_X0, SET_X1_AFTER_X0))

    class OneTick(TwoTicks):
        def tick(self, world, memory, choose, log=None):
            return Status.SUCCESS, world, 0

    result = verify_executable(OneTick(), task, Regime("init", "none", "declared"))
    assert result.verdict == CONVERGES and result.configurations == 1


class TwoChoices:
    """One tick in which two actions complete, with 3 and 2 outcomes; outcome k of the
    first sets bit k of the world (k < 2), the second's outcome 1 adds x1."""

    initial_memory = 0
    actions = ()

    def tick(self, world, memory, choose, log=None):
        a = choose(0, 3)
        b = choose(1, 2)
        world |= (X0 if a == 1 else 0) | (X1 if b == 1 else 0)
        return Status.RUNNING, world, memory + 1 if memory < 1 else memory

    def running_actions(self, memory):
        return ()


def test_tick_outcomes_enumerates_every_combination():
    outcomes = tick_outcomes(TwoChoices().tick, 0, 0)
    assert sorted(choices for choices, *_ in outcomes) == [(a, b) for a in range(3)
                                                           for b in range(2)]
    assert {w for _, _, w, _ in outcomes} == {0, X0, X1, X0 | X1}


def test_explore_deduplicates_configurations():
    graph = explore(TwoChoices(), fake_task(), (0,), False, 100)
    # (0, m0) then worlds {0, x0, x1, x0x1} with memory 1, which loop on themselves
    assert graph.size == 5
    assert graph.tick_count[0] == 6


def test_recoverable_states_decide_dead_ends():
    # the goal x0 is reachable with the skill `make_x0` from {} but not from {x1}
    # (make_x0 needs not x1); a tree failing in {x1} is not at fault, in {} it is.
    make_x0 = GroundSkill("make_x0", (), 0, X1, X0, 0)

    class FailAtOnce(TwoTicks):
        def tick(self, world, memory, choose, log=None):
            return Status.FAILURE, world, 0

    task = fake_task(skills=(make_x0,), goal_pos=X0, goal_neg=0)
    import dataclasses

    bad = verify_executable(FailAtOnce(), task, Regime("init", "none", "none"))
    assert [v.kind for v in bad.violations] == ["dead_end"]
    stuck = dataclasses.replace(task, initial=X1)
    fine = verify_executable(FailAtOnce(), stuck, Regime("init", "none", "none"))
    assert fine.verdict == CONVERGES
    assert fine.unrecoverable_states == 1 and fine.region_of_attraction == 0


@pytest.mark.parametrize("limit", [1, 2, 4])
def test_limit_counts_configurations(limit):
    from btsynth.errors import LimitReached

    with pytest.raises(LimitReached):
        explore(TwoChoices(), fake_task(), (0,), False, limit)
