"""Planner-derived trees replay their plan, skip done steps, redo undone ones, and converge.

One fast-downward plan per shipped domain (module fixture); the trees are ticked by our tick
engine, by BehaviorTree.CPP (behaviortreepy, loading our XML) and proved by the verifier.
"""

from __future__ import annotations

import pytest

from btsynth.bt.nodes import Status
from btsynth.bt.xml import read_xml_text, write_xml
from btsynth.sim.tick import compile_tree
from btsynth.synth.planner import rldc
from btsynth.synth.planner import up_planner as planners
from btsynth.task.regime import Regime
from btsynth.verify.verifier import verify
from tests.support.catalogue import ALL_DOMAINS, domain_id, load_task

GOOD_WEATHER = Regime("init", "none", "none")
MAX_TICKS = 2000


@pytest.fixture(scope="module")
def planned():
    """domain id -> (task, plan steps), planned once per module."""
    found = {}
    for paths in ALL_DOMAINS:
        task = load_task(paths)
        found[domain_id(paths)] = (task, planners.plan(task).steps)
    return found


def _rldc(task, steps):
    goal = task.spec.goal
    return rldc.rldc_tree(task, goal, planners.goal_masks(task, goal), (steps,))


def _parallel(task, steps):
    goal = task.spec.goal
    return rldc.parallel_tree(task, goal, planners.goal_masks(task, goal), steps)


def _success(index: int, n: int) -> int:
    return 0


def run(task, tree, world, undo_after=None):
    """Tick until the root stops RUNNING; returns (status, world, started ground skills).

    `undo_after=(k, before)`: a scripted disturbance that, right after the k-th completed
    action (1-based), puts the world back to `before` (undoing that step).
    """
    exe = compile_tree(tree, task, "none")
    memory = exe.initial_memory
    started, completed = [], 0
    for _ in range(MAX_TICKS):
        log: list = []
        status, world, memory = exe.tick(world, memory, _success, log)
        for event in log:
            if event[0] == "start":
                started.append(exe.actions[event[1]].skill)
            if event[0] == "complete":
                completed += 1
                if undo_after is not None and completed == undo_after[0]:
                    world = undo_after[1]
        if status != Status.RUNNING:
            return status, world, tuple(started)
    raise AssertionError(f"still RUNNING after {MAX_TICKS} ticks")


def states_along(task, steps):
    states = [task.initial]
    for skill in steps:
        states.append(skill.apply(states[-1]))
    return states


IDS = [domain_id(p) for p in ALL_DOMAINS]


@pytest.mark.parametrize("name", IDS)
def test_rldc_replays_the_plan_in_our_simulator(planned, name):
    task, steps = planned[name]
    status, world, started = run(task, _rldc(task, steps), task.initial)
    assert status == Status.SUCCESS and task.goal_holds(world)
    assert started == steps


@pytest.mark.parametrize("name", IDS)
def test_rldc_skips_steps_whose_effects_already_hold(planned, name):
    task, steps = planned[name]
    k = len(steps) // 2
    middle = states_along(task, steps)[k]
    status, world, started = run(task, _rldc(task, steps), middle)
    assert status == Status.SUCCESS and task.goal_holds(world)
    assert started == steps[k:]


@pytest.mark.parametrize("name", IDS)
def test_rldc_redoes_a_step_a_disturbance_undid(planned, name):
    task, steps = planned[name]
    k = max(1, len(steps) // 2)  # undo step k (1-based) right after it completes
    before = states_along(task, steps)[k - 1]
    status, world, started = run(task, _rldc(task, steps), task.initial, (k, before))
    assert status == Status.SUCCESS and task.goal_holds(world)
    assert started == steps[:k] + steps[k - 1:]


def test_rldc_steps_back_more_than_one_step():
    task = load_task(ALL_DOMAINS[[domain_id(p) for p in ALL_DOMAINS].index("pick_place")])
    steps = planners.plan(task).steps  # Pick, MoveTo, Place
    assert [s.skill for s in steps] == ["Pick", "MoveTo", "Place"]
    # right after MoveTo the box is back at the origin and the robot there, hand empty
    status, world, started = run(task, _rldc(task, steps), task.initial, (2, task.initial))
    assert status == Status.SUCCESS
    assert [s.skill for s in started] == ["Pick", "MoveTo", "Pick", "MoveTo", "Place"]


def test_rldc_root_succeeds_only_with_the_goal(planned):
    task, steps = planned["pick_place"]
    exe = compile_tree(_rldc(task, steps), task, "none")
    world, memory = task.initial, exe.initial_memory
    for _ in range(MAX_TICKS):
        status, world, memory = exe.tick(world, memory, _success)
        assert (status == Status.SUCCESS) == task.goal_holds(world) or status == Status.RUNNING
        if status != Status.RUNNING:
            break
    assert status == Status.SUCCESS


def test_rldc_fails_when_no_step_applies(planned):
    task, steps = planned["blocksworld/sussman"]
    dead = 0  # nothing true: no block anywhere, no step's condition holds
    status, _, started = run(task, _rldc(task, steps), dead)
    assert status == Status.FAILURE and started == ()


@pytest.mark.parametrize("name", IDS)
def test_rldc_replays_the_plan_in_behaviortree_cpp(planned, name):
    from btsynth.sim.btcpp import BtcppEngine
    from btsynth.sim.montecarlo import EVENT_WORDS

    task, steps = planned[name]
    tree = read_xml_text(write_xml(_rldc(task, steps)))  # what BehaviorTree.CPP gets
    session = BtcppEngine(tree, task, GOOD_WEATHER).session()
    world, started = task.initial, []
    suffix = f": {EVENT_WORDS['start']}"
    for _ in range(MAX_TICKS):
        status, world, events, _ = session.tick(world, lambda weights: 0)
        started.extend(e[:-len(suffix)] for e in events if e.endswith(suffix))
        if status != Status.RUNNING:
            break
    assert status == Status.SUCCESS and task.goal_holds(world)
    assert started == [s.name for s in steps]


@pytest.mark.parametrize("name", IDS)
def test_rldc_converges_from_init_in_good_weather(planned, name):
    task, steps = planned[name]
    result = verify(task, _rldc(task, steps), GOOD_WEATHER)
    assert result.verdict == "converges", result.violations


@pytest.mark.parametrize("name", IDS)
def test_parallel_shape_converges_from_init_in_good_weather(planned, name):
    task, steps = planned[name]
    result = verify(task, _parallel(task, steps), GOOD_WEATHER)
    assert result.verdict == "converges", result.violations


@pytest.mark.parametrize("name", IDS)
def test_parallel_shape_reaches_the_goal_and_runs_every_plan_step_once(planned, name):
    task, steps = planned[name]
    status, world, started = run(task, _parallel(task, steps), task.initial)
    assert status == Status.SUCCESS and task.goal_holds(world)
    assert sorted(s.name for s in started) == sorted(s.name for s in steps)


def test_parallel_shape_runs_independent_actions_at_once(planned):
    task, steps = planned["gripper/four_balls"]
    tree = _parallel(task, steps)
    assert any(n.kind == "Parallel" for n in tree.walk())
    exe = compile_tree(tree, task, "none")
    world, memory, most = task.initial, exe.initial_memory, 0
    for _ in range(MAX_TICKS):
        status, world, memory = exe.tick(world, memory, _success)
        most = max(most, len(exe.running_actions(memory)))
        if status != Status.RUNNING:
            break
    assert status == Status.SUCCESS and most >= 2


def test_parallel_shape_replays_in_behaviortree_cpp(planned):
    from btsynth.sim.btcpp import BtcppEngine

    task, steps = planned["gripper/four_balls"]
    tree = read_xml_text(write_xml(_parallel(task, steps)))
    session = BtcppEngine(tree, task, GOOD_WEATHER).session()
    world = task.initial
    for _ in range(MAX_TICKS):
        status, world, _, _ = session.tick(world, lambda weights: 0)
        if status != Status.RUNNING:
            break
    assert status == Status.SUCCESS and task.goal_holds(world)


def test_sequence_shape_is_the_plan_in_order(planned):
    task, steps = planned["pick_place"]
    tree = rldc.sequence_tree(task, steps)
    assert tree.kind == "Sequence"
    assert [(c.meta_value("_skill"), c.meta_value("_step")) for c in tree.children] == \
        [(s.skill, str(k)) for k, s in enumerate(steps, start=1)]
    status, world, started = run(task, tree, task.initial)
    assert status == Status.SUCCESS and started == steps


def test_action_nodes_carry_plan_step_provenance(planned):
    task, steps = planned["blocksworld/sussman"]
    actions = [n for n in _rldc(task, steps).walk() if n.meta_value("_step")]
    numbers = sorted(int(n.meta_value("_step")) for n in actions)
    assert numbers == list(range(1, len(steps) + 1))
    for node in actions:
        assert node.meta_value("_skill") == steps[int(node.meta_value("_step")) - 1].skill
