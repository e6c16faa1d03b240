"""The world-model binding (docs/design.md §5): conditions, durations, outcomes, halting, errors."""

from __future__ import annotations

import time

import pytest

from btsynth.bt.nodes import Category, Node, Status, control
from btsynth.errors import InputError, LimitReached
from btsynth.sim.tick import compile_tree
from btsynth.synth import idioms as build
from tests.support.pick_place import lit, pick_place_spec, pick_place_task, state

SPEC = pick_place_spec()
TASK = pick_place_task()


def cond(text):
    return build.literal(SPEC, lit(text))


def act(name, *args):
    return build.action(SPEC, name, args)


def never(i, n):
    raise AssertionError("choose must not be called")


def run(exe, world, ticks, choose=never, memory=None):
    memory = exe.initial_memory if memory is None else memory
    out = []
    for _ in range(ticks):
        log = []
        status, world, memory = exe.tick(world, memory, choose, log)
        out.append((status, log))
    return out, world, memory


def test_condition_tests_bits_and_static_atoms_are_constant():
    exe = compile_tree(control("Sequence", cond("robot_at(origin)"), cond("battery_ok")), TASK)
    assert exe.tick(TASK.initial, exe.initial_memory, never)[0] is Status.SUCCESS
    assert exe.tick(state(TASK, "robot_at(goal)"), exe.initial_memory, never)[0] is Status.FAILURE
    assert exe.initial_memory == () or all(v == 0 for v in exe.initial_memory)


def test_action_runs_for_its_duration_then_applies_effects():
    exe = compile_tree(act("MoveTo", "origin", "goal"), TASK)
    out, world, memory = run(exe, TASK.initial, 3)
    assert [s for s, _ in out] == [Status.RUNNING, Status.RUNNING, Status.SUCCESS]
    assert [log for _, log in out] == [[("start", 0)], [("running", 0)], [("complete", 0, 0)]]
    assert world == state(TASK, "robot_at(goal)", "object_at(box, origin)", "hand_empty")
    assert memory == exe.initial_memory
    assert exe.actions[0].outcomes == ("success",)


def test_running_actions_and_progress():
    exe = compile_tree(act("MoveTo", "origin", "goal"), TASK)
    status, world, memory = exe.tick(TASK.initial, exe.initial_memory, never)
    assert exe.running_actions(memory) == (0,) and exe.progress(memory, 0) == 1
    assert exe.running_actions(exe.initial_memory) == ()
    hash(memory)


def test_zero_duration_completes_on_the_starting_tick():
    world = state(TASK, "robot_at(goal)", "holding(box)")
    exe = compile_tree(act("Place", "box", "goal"), TASK)
    out, world, _ = run(exe, world, 1)
    assert out == [(Status.SUCCESS, [("start", 0), ("complete", 0, 0)])]
    assert world == state(TASK, "robot_at(goal)", "object_at(box, goal)", "hand_empty")


def test_fails_at_start_without_preconditions_and_at_completion_if_they_vanished():
    exe = compile_tree(act("MoveTo", "goal", "origin"), TASK)
    out, world, memory = run(exe, TASK.initial, 1)
    assert out == [(Status.FAILURE, [("fail_start", 0)])] and world == TASK.initial
    exe = compile_tree(act("MoveTo", "origin", "goal"), TASK)
    _, _, memory = run(exe, TASK.initial, 2)
    moved_away = state(TASK, "hand_empty")  # a disturbance removed robot_at(origin)
    status, world, memory = exe.tick(moved_away, memory, never, log := [])
    assert status is Status.FAILURE and world == moved_away and log == [("fail_complete", 0)]
    assert memory == exe.initial_memory


@pytest.mark.parametrize("failures, outcomes", [
    ("none", ("success",)),
    ("declared", ("success", "grasp_missed", "dropped")),
    ("any", ("success", "grasp_missed", "dropped", "failed_no_effect")),
])
def test_outcomes_per_failure_regime(failures, outcomes):
    exe = compile_tree(act("Pick", "box", "origin"), TASK, failures)
    assert exe.actions[0].outcomes == outcomes
    for k, name in enumerate(outcomes):
        calls = []

        def choose(i, n, k=k, calls=calls):
            calls.append((i, n))
            return k
        out, world, _ = run(exe, TASK.initial, 2, choose if len(outcomes) > 1 else never)
        assert calls == ([(0, len(outcomes))] if len(outcomes) > 1 else [])
        expected = {"success": (Status.SUCCESS, state(TASK, "robot_at(origin)", "holding(box)")),
                    "grasp_missed": (Status.FAILURE, TASK.initial),
                    "dropped": (Status.FAILURE, TASK.initial),
                    "failed_no_effect": (Status.FAILURE, TASK.initial)}[name]
        assert (out[-1][0], world) == expected
        assert out[-1][1] == [("complete", 0, k)]


def test_halted_action_loses_progress_and_has_no_effect():
    tree = control("ReactiveFallback", cond("hand_empty"), act("MoveTo", "origin", "goal"))
    exe = compile_tree(tree, TASK)
    world = state(TASK, "robot_at(origin)")
    out, _, memory = run(exe, world, 2)
    assert exe.running_actions(memory) == (0,)
    status, world2, memory = exe.tick(state(TASK, "robot_at(origin)", "hand_empty"), memory, never,
                                      log := [])
    assert status is Status.SUCCESS and log == [("halt", 0)]
    assert memory == exe.initial_memory and world2 == state(TASK, "robot_at(origin)", "hand_empty")
    out, _, _ = run(exe, world, 1, memory=memory)
    assert out[0][1] == [("start", 0)]  # starts over


def test_missing_ground_skill_always_fails_at_start():
    exe = compile_tree(act("MoveTo", "origin", "origin"), TASK)
    assert exe.actions[0].skill is None
    out, world, _ = run(exe, TASK.initial, 2)
    assert out == [(Status.FAILURE, [("fail_start", 0)])] * 2 and world == TASK.initial


def test_whole_tree_halt():
    exe = compile_tree(control("Parallel", act("MoveTo", "origin", "goal"),
                               act("Pick", "box", "origin")), TASK)
    _, world, memory = run(exe, TASK.initial, 1)
    assert exe.running_actions(memory) == (0, 1)
    world, memory = exe.halt(world, memory, log := [])
    assert log == [("halt", 0), ("halt", 1)] and memory == exe.initial_memory


@pytest.mark.parametrize("node, message", [
    (Node("Fly", Category.ACTION), "not a skill node"),
    (Node("Glows", Category.CONDITION), "not a predicate node"),
    (Node("RobotAt", Category.CONDITION, ports=(("x", "goal"),)), "needs ports"),
    (Node("RobotAt", Category.CONDITION, ports=(("l", "moon"),)), "not an object"),
    (Node("MoveTo", Category.ACTION, ports=(("to", "goal"), ("from", "origin"))), "in this order"),
    (control("Parallel", cond("hand_empty"), success_count="3"), "does not fit"),
])
def test_bad_leaves_are_input_errors(node, message):
    with pytest.raises(InputError, match=message) as caught:
        compile_tree(node, TASK, source="t.xml")
    assert caught.value.file == "t.xml"


def test_bad_failure_regime():
    with pytest.raises(InputError, match="failures must be one of"):
        compile_tree(cond("hand_empty"), TASK, "sometimes")


def test_pick_and_place_rldc_tree_reaches_the_goal():
    tree = build.rldc([cond("object_at(box, goal)")], [
        ([cond("holding(box)"), cond("robot_at(goal)")], act("Place", "box", "goal")),
        ([cond("holding(box)"), cond("robot_at(origin)")], act("MoveTo", "origin", "goal")),
        ([cond("robot_at(origin)"), cond("object_at(box, origin)"), cond("hand_empty")],
         act("Pick", "box", "origin")),
    ])
    exe = compile_tree(tree, TASK)
    world, memory = TASK.initial, exe.initial_memory
    statuses = []
    for _ in range(6):
        status, world, memory = exe.tick(world, memory, lambda i, n: 0)
        statuses.append(status)
    R, S = Status.RUNNING, Status.SUCCESS
    # each completed step returns SUCCESS from its fallback branch; ticking goes on
    assert statuses == [R, S, R, R, S, S]  # Pick 1+1, MoveTo 2+1, Place 0
    assert TASK.goal_holds(world) and memory == exe.initial_memory


def test_absurdly_deep_tree_is_an_input_error():
    node = cond("hand_empty")
    for _ in range(450):
        node = control("ForceSuccess", node)
    with pytest.raises(InputError, match="nested deeper"):
        compile_tree(node, TASK)


def test_functions_compiled_on_the_first_tick_draw_on_the_deadline():
    """A tree compiled within its deadline, first ticked after it: the functions that tick
    compiles stop at the deadline (LimitReached), not after compiling all of them."""
    tree = control("AlwaysSuccess")
    for _ in range(8):  # 2^8 constants under Sequences: each Sequence a function
        tree = control("Sequence", tree, control("Sequence", tree))
    deadline = time.monotonic() + 60
    exe = compile_tree(tree, TASK, deadline=deadline)
    assert exe.tick(TASK.initial, exe.initial_memory, never)[0] is Status.SUCCESS
    late = compile_tree(tree, TASK, deadline=time.monotonic() - 1)  # nothing left
    with pytest.raises(LimitReached, match="`timeout` ran out while compiling the tree"):
        late.tick(TASK.initial, late.initial_memory, never)
