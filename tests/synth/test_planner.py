"""Running unified-planning engines: plans, validation, unsolvable and missing engines."""

from __future__ import annotations

import pytest

from btsynth.errors import NoTreeError, ToolError
from btsynth.synth.planner import up_planner as planners
from tests.support.catalogue import ALL_DOMAINS, domain_id, load_task, pddl_pair, spec_path


def _replays(task, steps) -> bool:
    state = task.initial
    for skill in steps:
        if not skill.applicable(state):
            return False
        state = skill.apply(state)
    return task.goal_holds(state)


@pytest.mark.parametrize("paths", ALL_DOMAINS, ids=domain_id)
def test_pyperplan_plans_reach_the_goal_in_the_ground_task(paths):
    """(fast-downward's plans for every domain are replayed in test_rldc_replay.py.)"""
    task = load_task(paths)
    found = planners.plan(task, engine="pyperplan", timeout=60)
    assert found.engine == "pyperplan" and found.start == task.initial
    assert _replays(task, found.steps)


def test_plan_from_another_state_to_another_goal():
    task = load_task((spec_path("two_rooms"),))
    goal = task.spec.goal
    first = planners.plan(task)
    middle = first.steps[0].apply(task.initial)
    again = planners.plan(task, start=middle, goal=goal)
    state = middle
    for skill in again.steps:
        assert skill.applicable(state)
        state = skill.apply(state)
    assert task.goal_holds(state)


def test_fast_downward_is_deterministic():
    task = load_task(pddl_pair("logistics", "two_cities"))
    assert planners.plan(task).steps == planners.plan(task).steps


def test_unknown_engine_is_a_tool_error_naming_the_installed_ones():
    task = load_task((spec_path("two_rooms"),))
    with pytest.raises(ToolError, match="'no-such-planner' is not installed.*fast-downward"):
        planners.plan(task, engine="no-such-planner")


def test_unsolvable_proven_by_fast_downward():
    task = load_task((spec_path("unsolvable"),))
    with pytest.raises(NoTreeError, match="proved the problem unsolvable"):
        planners.plan(task)


def test_pyperplan_says_it_found_no_plan_without_claiming_a_proof():
    task = load_task((spec_path("unsolvable"),))
    with pytest.raises(NoTreeError, match="found no plan"):
        planners.plan(task, engine="pyperplan")


def test_timeout_must_be_positive():
    from btsynth.errors import InputError

    task = load_task((spec_path("two_rooms"),))
    with pytest.raises(InputError, match="`timeout` must be a positive number"):
        planners.plan(task, timeout=0)


@pytest.mark.parametrize("status, error, text", [
    ("TIMEOUT", ToolError, "timed out after 5 s"),
    ("MEMOUT", ToolError, "MEMOUT"),
    ("INTERNAL_ERROR", ToolError, "(?s)INTERNAL_ERROR.*translator died"),
    ("UNSUPPORTED_PROBLEM", ToolError, "UNSUPPORTED_PROBLEM"),
    ("UNSOLVABLE_PROVEN", NoTreeError, "proved"),
])
def test_each_non_plan_status_maps_to_its_error(status, error, text):
    raw = planners.RawPlan("some-engine", status, (), "", "translator died", 0.1)
    with pytest.raises(error, match=text):
        planners.check_result(raw, 5)


def test_a_plan_the_validator_rejects_is_a_tool_error():
    raw = planners.RawPlan("e", "SOLVED_SATISFICING", (("a", ()),), "INVALID",
                           "INAPPLICABLE_ACTION", 0.1)
    with pytest.raises(ToolError, match="validator finds invalid: INAPPLICABLE_ACTION"):
        planners.check_result(raw, None)


def test_plan_naming_an_unknown_action_is_a_tool_error():
    task = load_task((spec_path("two_rooms"),))
    raw = planners.RawPlan("e", "SOLVED_SATISFICING", (("Teleport", ()),), "VALID", "", 0.1)
    with pytest.raises(ToolError, match="step 1 Teleport"):
        planners.ground_steps(task, raw, task.initial, planners.goal_masks(task, task.spec.goal))


# Engines that crash, raise, hang or answer an invalid plan: tests/test_tool_errors.py.
