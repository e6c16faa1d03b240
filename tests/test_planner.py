"""Running unified-planning engines: plans, validation, and every way an engine can fail."""

from __future__ import annotations

import os
import time

import pytest

from catalogue import ALL_DOMAINS, domain_id, load_task, pddl_pair, spec_path

from btsynth.errors import NoTreeError, ToolError
from btsynth.spec.up_bridge import to_problem
from btsynth.synth import planner as planners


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
    with pytest.raises(InputError, match="--timeout"):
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


# -- fake engines, registered with unified-planning's factory, run in the child process ----

from unified_planning.engines import Engine, PlanGenerationResult, PlanGenerationResultStatus  # noqa: E402
from unified_planning.engines.mixins import OneshotPlannerMixin  # noqa: E402
from unified_planning.model import ProblemKind  # noqa: E402
from unified_planning.plans import ActionInstance, SequentialPlan  # noqa: E402


class _Fake(Engine, OneshotPlannerMixin):
    def __init__(self, **options):
        Engine.__init__(self)
        OneshotPlannerMixin.__init__(self)

    @property
    def name(self) -> str:
        return type(self).__name__

    @staticmethod
    def supported_kind() -> ProblemKind:
        return ProblemKind()

    @staticmethod
    def supports(problem_kind) -> bool:
        return True

    def _solve(self, problem, heuristic=None, timeout=None, output_stream=None):
        raise NotImplementedError


class SleepingPlanner(_Fake):
    def _solve(self, problem, heuristic=None, timeout=None, output_stream=None):
        time.sleep(60)


class CrashingPlanner(_Fake):
    def _solve(self, problem, heuristic=None, timeout=None, output_stream=None):
        os._exit(7)


class RaisingPlanner(_Fake):
    def _solve(self, problem, heuristic=None, timeout=None, output_stream=None):
        raise RuntimeError("segfault in the heuristic")


class GarbagePlanner(_Fake):
    """Answers a plan whose first action is not applicable."""

    def _solve(self, problem, heuristic=None, timeout=None, output_stream=None):
        action = problem.action("Place")
        step = ActionInstance(action, (problem.object("box"), problem.object("goal")))
        return PlanGenerationResult(PlanGenerationResultStatus.SOLVED_SATISFICING,
                                    SequentialPlan([step]), self.name)


@pytest.fixture(scope="module")
def fakes():
    problem = to_problem(load_task(ALL_DOMAINS[[domain_id(p) for p in ALL_DOMAINS]
                                               .index("pick_place")]).spec)
    factory = problem.environment.factory
    for cls in (SleepingPlanner, CrashingPlanner, RaisingPlanner, GarbagePlanner):
        if cls.__name__ not in factory.engines:
            factory.add_engine(cls.__name__, __name__, cls.__name__)
    return problem


def test_timeout_is_enforced_even_when_the_engine_ignores_it(fakes, monkeypatch):
    monkeypatch.setattr(planners, "GRACE_SECONDS", 0.1)
    with pytest.raises(ToolError, match="SleepingPlanner timed out after 0.5 s"):
        planners.run_engine(fakes, "SleepingPlanner", timeout=0.5)


def test_a_crashing_engine_is_a_tool_error(fakes):
    with pytest.raises(ToolError, match="CrashingPlanner crashed .*code 7"):
        planners.run_engine(fakes, "CrashingPlanner", timeout=30)


def test_an_engine_exception_is_a_tool_error_with_its_message(fakes):
    with pytest.raises(ToolError, match="RuntimeError: segfault in the heuristic"):
        planners.run_engine(fakes, "RaisingPlanner", timeout=30)


def test_a_garbage_plan_is_caught_by_unified_planning_validation(fakes):
    raw = planners.run_engine(fakes, "GarbagePlanner", timeout=30)
    assert raw.validation == "INVALID"
    with pytest.raises(ToolError, match="validator finds invalid"):
        planners.check_result(raw, 30)
