"""The convergence verifier on hand-written trees (tests/trees/) in the example specs."""

from __future__ import annotations

import dataclasses

import pytest

from btsynth.bt.xml import read_xml
from btsynth.domain.load import load_domain
from btsynth.errors import LimitReached
from btsynth.sim.montecarlo import OurEngine, Probabilities, run_once
from btsynth.task.ground import ground
from btsynth.task.regime import Regime, regime_for
from btsynth.verify.verifier import (
    CONVERGES,
    DEAD_END,
    DOES_NOT_CONVERGE,
    FALSE_SUCCESS,
    LIVELOCK,
    start_worlds,
    verify,
)
from tests.support.catalogue import TREES_DIR, spec_path
from tests.support.replays import replay_violation

TREES = TREES_DIR


def task_of(name: str):
    return ground(load_domain([str(spec_path(name))]))


def tree_of(name: str):
    return read_xml(str(TREES / f"{name}.xml"))


@pytest.fixture(scope="module")
def two_rooms():
    return task_of("two_rooms")


@pytest.fixture(scope="module")
def conflict():
    return task_of("conflict")


def kinds(result) -> list[str]:
    return [v.kind for v in result.violations]


# ------------------------------------------------------------------ verdicts


def test_good_weather_sequence_converges_without_failures_or_disturbances(two_rooms):
    result = verify(two_rooms, tree_of("two_rooms_sequence"), Regime("init", "none", "none"))
    assert result.verdict == CONVERGES
    assert result.violations == () and result.counterexample == ()
    assert result.region_of_attraction == result.states_considered == 1
    # OpenDoor (1 tick running, completes on tick 2 and GoThrough starts), GoThrough (2 more
    # ticks running, completes on tick 4)
    assert result.acyclic and result.worst_case_ticks == 4


def test_good_weather_sequence_does_not_converge_with_disturbances(two_rooms):
    result = verify(two_rooms, tree_of("two_rooms_sequence"), Regime("init", "none", "declared"))
    assert result.verdict == DOES_NOT_CONVERGE
    assert kinds(result) == [DEAD_END]
    events = [s.event for s in result.counterexample]
    assert "disturbance" in events
    assert result.counterexample[-1].status == "FAILURE"
    assert result.worst_case_ticks is None
    assert result.region_of_attraction == 0


def test_sequence_without_recovery_is_a_dead_end_under_declared_failures(two_rooms):
    result = verify(two_rooms, tree_of("two_rooms_sequence"), Regime("init", "declared", "none"))
    assert kinds(result) == [DEAD_END]
    last = result.counterexample[-1]
    assert (last.action, last.outcome, last.status) == ("OpenDoor", "handle_slipped", "FAILURE")
    assert len(result.counterexample) == 2  # start OpenDoor, it slips


@pytest.mark.parametrize("start", ["init", "all"])
def test_sound_rldc_converges_under_failures_and_disturbances(two_rooms, start):
    result = verify(two_rooms, tree_of("two_rooms_rldc"), Regime(start, "declared", "declared"))
    assert result.verdict == CONVERGES, result.violations
    assert result.region_of_attraction == result.states_considered
    # retries close a cycle through failures, yet after the last failure the nominal run
    # (OpenDoor 2 ticks, GoThrough 3, the goal check) ends within 7 ticks
    assert result.worst_case_ticks == 7 and not result.acyclic


def test_sound_rldc_worst_case_ticks(conflict):
    result = verify(conflict, tree_of("conflict_rldc"), regime_for(conflict.spec))
    assert result.verdict == CONVERGES
    # Pick 2 ticks, MoveTo (duration 2) 3 ticks, Place 2 ticks, then the goal check
    assert result.worst_case_ticks == 8


def test_intermediate_success_is_a_false_success(conflict):
    result = verify(conflict, tree_of("conflict_false_success"), regime_for(conflict.spec))
    assert kinds(result) == [FALSE_SUCCESS]
    last = result.counterexample[-1]
    assert last.status == "SUCCESS"
    assert "object_at(box, goal)" not in last.world_after
    assert last.action == "Pick(box, origin)" and last.outcome == "success"


def test_naive_ppa_conflict_is_a_livelock(conflict):
    result = verify(conflict, tree_of("conflict_ppa"), regime_for(conflict.spec))
    assert kinds(result) == [LIVELOCK]
    actions = " ".join(s.action for s in result.counterexample)
    assert "MoveTo(origin, goal)" in actions and "MoveTo(goal, origin)" in actions
    assert "repeat forever" in result.violations[0].explanation
    assert all(s.status == "RUNNING" for s in result.counterexample)


def test_dead_end_from_all_states(conflict):
    result = verify(conflict, tree_of("conflict_rldc"), Regime("all", "none", "none"))
    assert kinds(result) == [DEAD_END]
    # robot at the goal, box at the origin: no step of the chain applies
    assert result.counterexample[0].world == ("hand_empty", "object_at(box, origin)",
                                               "robot_at(goal)")
    assert len(result.counterexample) == 1


def test_limit_reached_is_not_a_verdict(two_rooms):
    with pytest.raises(LimitReached, match="search limit reached: 3 configurations"):
        verify(two_rooms, tree_of("two_rooms_rldc"), Regime("init", "declared", "declared"),
               max_configurations=3)
    # from all, every start state needs a configuration: the world states are bounded too
    with pytest.raises(LimitReached, match="more than 3 reachable world states"):
        verify(two_rooms, tree_of("two_rooms_rldc"), Regime("all", "declared", "declared"),
               max_configurations=3)


# ------------------------------------------------------------------ counterexamples replayed


CASES = [("two_rooms", "two_rooms_sequence", Regime("init", "none", "declared")),
         ("two_rooms", "two_rooms_sequence", Regime("all", "declared", "declared")),
         ("conflict", "conflict_false_success", Regime("init", "none", "none")),
         ("conflict", "conflict_ppa", Regime("all", "none", "none")),
         ("conflict", "conflict_rldc", Regime("all", "any", "none"))]


@pytest.mark.parametrize("spec_name, tree_name, regime", CASES)
@pytest.mark.parametrize("engine_name", ["ours", "btcpp"])
def test_counterexamples_replay_step_by_step(spec_name, tree_name, regime, engine_name):
    from btsynth.sim.montecarlo import make_engine

    task = task_of(spec_name)
    tree = tree_of(tree_name)
    result = verify(task, tree, regime)
    assert result.violations
    engine = make_engine(engine_name, tree, task, regime)
    for violation in result.violations:
        replayed = replay_violation(engine, task, regime, violation)
        if violation.kind not in (DEAD_END, FALSE_SUCCESS):  # livelock: the root keeps running
            assert all(d.status in ("RUNNING", "") for d in replayed)



# ------------------------------------------------------------------ region of attraction


@pytest.mark.parametrize("tree_name", ["conflict_rldc", "conflict_ppa", "conflict_false_success"])
def test_region_of_attraction_matches_deterministic_runs(conflict, tree_name):
    """Without failures and disturbances each start state has exactly one run: simulate it."""
    tree = tree_of(tree_name)
    regime = Regime("all", "none", "none")
    result = verify(conflict, tree, regime)
    engine = OurEngine(tree, conflict, regime)
    import random

    converging = 0
    starts = start_worlds(conflict, regime)
    for i, start in enumerate(starts):
        run = run_once(engine, conflict, regime, random.Random(0), Probabilities(), 200, i,
                       start, trace=False)
        converging += run.outcome == "success"
    assert result.states_considered == len(starts)
    assert result.region_of_attraction == converging


@pytest.mark.parametrize("tree_name, regime", [
    ("two_rooms_sequence", Regime("all", "declared", "declared")),
    ("two_rooms_sequence", Regime("all", "none", "none")),
    ("two_rooms_rldc", Regime("all", "any", "declared")),
    ("conflict_rldc", Regime("all", "any", "none"))])
def test_region_of_attraction_matches_one_verification_per_start_state(tree_name, regime):
    task = task_of("two_rooms" if tree_name.startswith("two_rooms") else "conflict")
    tree = tree_of(tree_name)
    result = verify(task, tree, regime)
    one_by_one = 0
    for start in start_worlds(task, regime):
        single = verify(dataclasses.replace(task, initial=start), tree,
                        dataclasses.replace(regime, start="init"))
        one_by_one += single.converges
    assert result.region_of_attraction == one_by_one


def test_world_state_counts_match_brute_force(two_rooms):
    from tests.support.catalogue import world_states

    regime = Regime("all", "declared", "declared")
    result = verify(two_rooms, tree_of("two_rooms_rldc"), regime)
    assert result.states_considered == len(world_states(two_rooms))
    assert result.world_states <= result.configurations


def test_json_has_the_contract_keys(conflict):
    result = verify(conflict, tree_of("conflict_ppa"), regime_for(conflict.spec))
    data = result.to_json()
    for key in ("verdict", "configurations", "world_states", "region_of_attraction",
                "states_considered", "worst_case_ticks", "seconds", "counterexample",
                "violations"):
        assert key in data
    assert data["verdict"] == DOES_NOT_CONVERGE
    assert data["counterexample"][0]["event"] == "tick"


def test_regime_defaults_spec_block_and_flags(conflict, two_rooms):
    from btsynth.errors import InputError

    assert regime_for(conflict.spec) == Regime("init", "none", "none")  # its verify: block
    assert regime_for(conflict.spec, failures="any") == Regime("init", "any", "none")
    assert regime_for(two_rooms.spec, start="all").start == "all"
    with pytest.raises(InputError, match="failures regime must be one of"):
        Regime("init", "sometimes", "none")


def test_plain_pddl_pair_declares_nothing():
    from tests.support.catalogue import pddl_pair

    task = ground(load_domain([str(p) for p in pddl_pair("blocksworld", "sussman")]))
    assert regime_for(task.spec) == Regime()
    assert not task.disturbances and not any(s.failures for s in task.skills)


@pytest.mark.parametrize("failures", ["none", "declared", "any"])
def test_parallel_tree_converges_with_several_completions_per_tick(two_rooms, failures):
    from btsynth.sim.tick import compile_tree
    from btsynth.verify.explore import explore

    tree = tree_of("two_rooms_parallel")
    regime = Regime("all", failures, "declared")
    result = verify(two_rooms, tree, regime)
    assert result.verdict == CONVERGES
    assert result.region_of_attraction == result.states_considered == 8
    graph = explore(compile_tree(tree, two_rooms, failures), two_rooms,
                    start_worlds(two_rooms, regime), True, 10_000)
    most_choices = max(len(label) for label in graph.labels)
    # both arms' OpenDoor complete in one tick; the second draws an outcome when the first
    # failed (when it succeeded, the door is open and the second fails on completion); under
    # "any", SwitchOnLight (duration 0, the light went off meanwhile) may draw a third
    assert most_choices == {"none": 0, "declared": 2, "any": 3}[failures]
