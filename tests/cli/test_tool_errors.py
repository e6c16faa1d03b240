"""Planner trouble (docs/design.md §8): an engine that crashes, hangs, raises, answers garbage or an
invalid plan is a ToolError (exit 3) that quotes what the engine said; no tree is written.

The fake engines below are registered in unified-planning's factory under `btsynth-fake-*`
and driven through `btsynth.synth.planner.up_planner` and `btsynth generate --method planner`."""

from __future__ import annotations

import os
import signal
import time

import pytest
import unified_planning.engines as up_engines
from unified_planning.engines.mixins import OneshotPlannerMixin
from unified_planning.engines.results import LogLevel, LogMessage, PlanGenerationResult
from unified_planning.environment import get_environment
from unified_planning.model import ProblemKind
from unified_planning.plans import ActionInstance, SequentialPlan

from btsynth.errors import EXIT_TOOL_FAILED, ToolError
from btsynth.synth.planner import up_planner as planner
from btsynth_cli.main import main
from tests.support.catalogue import load_task, spec_path

RAISE_WORDS = "heuristic table overflowed at depth 42"
LOG_WORDS = "search ran out of memory after 1234 expansions"


class _Fake(up_engines.Engine, OneshotPlannerMixin):
    """A OneshotPlanner that claims every problem kind and misbehaves in `answer`."""

    def __init__(self, **options):
        up_engines.Engine.__init__(self)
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
        return self.answer(problem)


class RaisingPlanner(_Fake):
    def answer(self, problem):
        raise RuntimeError(RAISE_WORDS)


class CrashingPlanner(_Fake):
    def answer(self, problem):
        os.kill(os.getpid(), signal.SIGSEGV)


class ExitingPlanner(_Fake):
    def answer(self, problem):
        os._exit(7)


class SleepingPlanner(_Fake):
    def answer(self, problem):  # ignores every timeout, as some engines do
        time.sleep(120)


class GarbagePlanner(_Fake):
    def answer(self, problem):
        return "SOLVED! (move a b) (move b c)"


class InternalErrorPlanner(_Fake):
    def answer(self, problem):
        return PlanGenerationResult(
            up_engines.PlanGenerationResultStatus.INTERNAL_ERROR, None, self.name,
            log_messages=[LogMessage(LogLevel.INFO, "parsing done"),
                          LogMessage(LogLevel.ERROR, LOG_WORDS)])


class InvalidPlanPlanner(_Fake):
    def answer(self, problem):  # the first action, with its first objects, done twice
        action = problem.actions[0]
        objects = [next(iter(problem.objects(p.type))) for p in action.parameters]
        step = ActionInstance(action, tuple(objects))
        return PlanGenerationResult(up_engines.PlanGenerationResultStatus.SOLVED_SATISFICING,
                                    SequentialPlan([step, step]), self.name)


FAKES = {f"btsynth-fake-{cls.__name__.removesuffix('Planner').lower()}": cls.__name__
         for cls in (RaisingPlanner, CrashingPlanner, ExitingPlanner, SleepingPlanner,
                     GarbagePlanner, InternalErrorPlanner, InvalidPlanPlanner)}


@pytest.fixture(scope="module", autouse=True)
def fake_engines():
    """The fakes in the global factory for this module's tests, and out of it afterwards."""
    factory = get_environment().factory
    for name, class_name in FAKES.items():
        if name not in factory.engines:
            factory.add_engine(name, __name__, class_name)
    yield
    for name in FAKES:  # the factory has no public removal; keep other tests' view clean
        factory._engines.pop(name, None)
        if name in factory._preference_list:
            factory._preference_list.remove(name)


@pytest.fixture(scope="module")
def task():
    return load_task((spec_path("two_rooms"),))


@pytest.mark.parametrize("engine, timeout, words", [
    ("btsynth-fake-raising", None, RAISE_WORDS),
    ("btsynth-fake-crashing", None, "crashed"),
    ("btsynth-fake-exiting", None, "code 7"),
    ("btsynth-fake-sleeping", 0.3, "timed out after 0.3 s"),
    ("btsynth-fake-garbage", None, "failed"),
    ("btsynth-fake-internalerror", None, LOG_WORDS),
    ("btsynth-fake-invalidplan", None, "validator"),
])
def test_a_misbehaving_engine_is_a_tool_error_with_its_words(task, engine, timeout, words):
    began = time.monotonic()
    with pytest.raises(ToolError) as caught:
        planner.plan(task, engine=engine, timeout=timeout)
    message = str(caught.value)
    assert engine in message and words in message, message
    assert caught.value.exit_code == EXIT_TOOL_FAILED
    if timeout is not None:  # the hung engine was killed, not waited for
        assert time.monotonic() - began < 60


def test_an_unknown_engine_names_the_installed_ones(task):
    with pytest.raises(ToolError, match="not installed") as caught:
        planner.plan(task, engine="no-such-planner")
    assert "btsynth-fake-raising" in str(caught.value)


# the planner module reports an answer that is not a PlanGenerationResult by the Python error
# it causes ("'str' object has no attribute 'status'"), not by what the engine answered
@pytest.mark.parametrize("engine, words", [("btsynth-fake-raising", RAISE_WORDS),
                                           ("btsynth-fake-internalerror", LOG_WORDS),
                                           ("btsynth-fake-garbage", "SOLVED!")])
def test_generate_with_a_failing_planner_exits_3_and_writes_nothing(tmp_path, capsys, engine,
                                                                    words):
    out = tmp_path / "tree.xml"
    code = main(["generate", str(spec_path("two_rooms")), "--method", "planner",
                 "--planner", engine, "-o", str(out)])
    err = capsys.readouterr().err
    assert code == EXIT_TOOL_FAILED, err
    assert words in err and "Traceback" not in err, err
    assert list(tmp_path.iterdir()) == []


def test_generate_with_a_hanging_planner_and_timeout_exits_3(tmp_path, capsys):
    """The engine is killed when the command's budget ends, not `GRACE_SECONDS` after it."""
    out = tmp_path / "tree.xml"
    began = time.monotonic()
    code = main(["generate", str(spec_path("two_rooms")), "--method", "planner",
                 "--planner", "btsynth-fake-sleeping", "--timeout", "0.3", "-o", str(out)])
    took = time.monotonic() - began
    err = capsys.readouterr().err
    assert code == EXIT_TOOL_FAILED and "the --timeout budget of the synthesis ran out" in err, err
    assert took < 0.3 + planner.GRACE_SECONDS / 2, took
    assert not out.exists()
