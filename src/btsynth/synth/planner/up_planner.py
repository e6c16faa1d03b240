"""Running a unified-planning OneshotPlanner engine and mapping its plan onto the ground task.

The engine runs in a forked child process, in its own process group, so that a timeout is
enforced for every engine (pyperplan ignores `timeout=`) and a crashing engine cannot take the
caller down: on timeout the whole group (the engine's own subprocesses included) is killed.
The child also works in a private temporary directory (fast-downward writes `output.sas`
into the working directory, so two runs in one directory would read each other's files).
The child sends back only plain data: the result status, the plan as (action name, object
names) pairs, unified-planning's own validation of that plan, and the engine's log.

Errors: an unknown engine, a crash, a timeout or an invalid plan raise `ToolError` (exit 3);
an unsolvable problem raises `NoTreeError` (exit 1).
"""

from __future__ import annotations

import dataclasses
import faulthandler
import multiprocessing
import os
import signal
import tempfile
import time
import warnings
from dataclasses import dataclass

from unified_planning.engines.results import PlanGenerationResult

from btsynth.domain.model import Atom, Literal, Spec
from btsynth.errors import InputError, NoTreeError, ToolError
from btsynth.task.ground import GroundSkill, GroundTask

DEFAULT_ENGINE = "fast-downward"
GRACE_SECONDS = 2.0  # how long past --timeout the engine may take to report its own timeout
LOG_LINES = 12  # engine log lines quoted in an error message

SOLVED = ("SOLVED_SATISFICING", "SOLVED_OPTIMALLY")


@dataclass(frozen=True)
class RawPlan:
    """What the engine answered, as plain data."""

    engine: str
    status: str  # a PlanGenerationResultStatus name
    actions: tuple[tuple[str, tuple[str, ...]], ...]  # (UP action name, object names)
    validation: str  # a ValidationResultStatus name, or "" when there was no plan
    reason: str  # the validator's reason, or the engine's log tail
    seconds: float


@dataclass(frozen=True)
class Plan:
    """A validated plan, as ground skills of the task, from `start` to the goal."""

    engine: str
    start: int  # the world state it was planned from
    steps: tuple[GroundSkill, ...]
    optimal: bool
    seconds: float


def installed_planners(environment=None) -> tuple[str, ...]:
    """Names of the OneshotPlanner engines unified-planning can create, sorted."""
    from unified_planning.engines.mixins import OneshotPlannerMixin
    from unified_planning.environment import get_environment

    factory = (environment or get_environment()).factory
    return tuple(sorted(name for name in factory.engines
                        if issubclass(factory.engine(name), OneshotPlannerMixin)))


def _log_tail(log_messages) -> str:
    text = "\n".join(m.message for m in (log_messages or ()) if m.message.strip())
    lines = [line for line in text.splitlines() if line.strip()]
    return "\n".join(lines[-LOG_LINES:])


def _object_name(parameter) -> str:
    return parameter.object().name if parameter.is_object_exp() else str(parameter)


# problem-kind feature an engine may lack -> the unified-planning compilation that removes it
COMPILATIONS = (("FORALL_EFFECTS", "QUANTIFIERS_REMOVING"), ("EQUALITIES", "GROUNDING"),
                ("NEGATIVE_CONDITIONS", "NEGATIVE_CONDITIONS_REMOVING"))


def _compiled_for(engine_class, problem):
    """The problem compiled until the engine supports it, and the plan map-backs (last first)."""
    if engine_class.supports(problem.kind):
        return problem, ()
    from unified_planning.engines import CompilationKind

    map_backs = []
    for feature, kind_name in COMPILATIONS:
        kind = CompilationKind[kind_name]
        if feature not in problem.kind.features:
            continue
        with problem.environment.factory.Compiler(problem_kind=problem.kind,
                                                  compilation_kind=kind) as compiler:
            compiled = compiler.compile(problem, kind)
        problem = compiled.problem
        map_backs.append(compiled.map_back_action_instance)
        if engine_class.supports(problem.kind):
            break
    return problem, tuple(reversed(map_backs))


def _solve_here(problem, engine: str, timeout: float | None):
    """Run the engine in this process; returns the message tuple the child sends."""
    factory = problem.environment.factory
    problem.environment.credits_stream = None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        solvable, map_backs = _compiled_for(factory.engine(engine), problem)
        with factory.OneshotPlanner(name=engine, problem_kind=solvable.kind) as planner:
            result = planner.solve(solvable, timeout=timeout)
        if not isinstance(result, PlanGenerationResult):  # an engine that breaks UP's contract
            return ("error", "garbage", f"answered {str(result)[:500]!r} instead of a "
                                        "plan generation result")
        status = result.status.name
        if result.plan is None or status not in SOLVED:
            return ("result", status, (), "", _log_tail(result.log_messages))
        found = result.plan
        for map_back in map_backs:
            found = found.replace_action_instances(map_back)
        actions = tuple((a.action.name, tuple(_object_name(p) for p in a.actual_parameters))
                        for a in found.actions)
        with factory.PlanValidator(problem_kind=problem.kind,
                                   plan_kind=found.kind) as validator:
            checked = validator.validate(problem, found)
        return ("result", status, actions, checked.status.name, str(checked.reason or ""))


def _child(conn, problem, engine: str, timeout: float | None) -> None:
    os.setpgrp()
    faulthandler.disable()  # an engine that crashes is reported by the parent, in one line
    try:
        # fast-downward writes its intermediate `output.sas` into the working directory:
        # a private one keeps concurrent runs from reading each other's files
        with tempfile.TemporaryDirectory(prefix="btsynth-planner-") as private:
            os.chdir(private)
            message = _solve_here(problem, engine, timeout)
    except BaseException as error:  # noqa: BLE001 - everything goes back to the parent
        message = ("error", type(error).__name__, str(error))
    try:
        conn.send(message)
    finally:
        conn.close()
        os._exit(0)


def _kill_group(process) -> None:
    try:
        os.killpg(process.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    process.join()


def run_engine(problem, engine: str = DEFAULT_ENGINE, timeout: float | None = None,
               grace: float = GRACE_SECONDS) -> RawPlan:
    """Solve a unified-planning Problem with the named engine, in a child process, which is
    killed `grace` seconds after `timeout` if it has not answered by then (0: at `timeout`,
    when it is what is left of a larger budget that ends there)."""
    if timeout is not None and timeout <= 0:
        raise InputError(f"`timeout` must be a positive number of seconds, got {timeout}")
    known = installed_planners(problem.environment)
    if engine not in known:
        raise ToolError(f"planner engine {engine!r} is not installed; installed OneshotPlanner "
                        f"engines: {', '.join(known) or 'none'}")
    context = multiprocessing.get_context("fork")
    receive, send = context.Pipe(duplex=False)
    process = context.Process(target=_child, args=(send, problem, engine, timeout), daemon=True)
    began = time.monotonic()
    process.start()
    send.close()
    try:
        wait = None if timeout is None else timeout + grace
        if not receive.poll(wait):
            _kill_group(process)
            raise ToolError(f"planner {engine} timed out after {timeout:g} s")
        try:
            message = receive.recv()
        except EOFError:
            process.join()
            raise ToolError(f"planner {engine} crashed (its process exited with code "
                            f"{process.exitcode} without an answer)") from None
    finally:
        if process.is_alive():
            process.join(1.0)
        if process.is_alive():
            _kill_group(process)
        receive.close()
    seconds = time.monotonic() - began
    if message[0] == "error":
        _, kind, text = message
        raise ToolError(f"planner {engine} failed: {kind}: {text}".rstrip(": "))
    _, status, actions, validation, reason = message
    return RawPlan(engine, status, tuple(actions), validation, reason, seconds)


def check_result(raw: RawPlan, timeout: float | None) -> None:
    """Raise the error a non-plan answer means; return when `raw` holds a valid plan."""
    if raw.status in SOLVED:
        if raw.validation != "VALID":
            raise ToolError(f"planner {raw.engine} returned a plan that unified-planning's plan "
                            f"validator finds {raw.validation.lower() or 'unchecked'}: "
                            f"{raw.reason}".rstrip(": "))
        return
    if raw.status == "UNSOLVABLE_PROVEN":
        raise NoTreeError(f"planner {raw.engine} proved the problem unsolvable: "
                          "the goal cannot be reached from the initial state")
    if raw.status == "UNSOLVABLE_INCOMPLETELY":
        raise NoTreeError(f"planner {raw.engine} found no plan (its search gave up without a "
                          "proof that none exists)")
    if raw.status == "TIMEOUT":
        limit = f" after {timeout:g} s" if timeout is not None else ""
        raise ToolError(f"planner {raw.engine} timed out{limit}")
    detail = f"\n{raw.reason}" if raw.reason else ""
    raise ToolError(f"planner {raw.engine} answered {raw.status}{detail}")


def _name_map(up_names, spec_names) -> dict[str, str]:
    """unified-planning name -> spec name: exact, else the unique match ignoring case and
    `-`/`_`."""
    def key(name: str) -> str:
        return name.lower().replace("-", "_")

    by_key: dict[str, list[str]] = {}
    for name in sorted(spec_names):
        by_key.setdefault(key(name), []).append(name)
    mapping = {}
    for up_name in up_names:
        if up_name in spec_names:
            mapping[up_name] = up_name
        elif len(by_key.get(key(up_name), ())) == 1:
            mapping[up_name] = by_key[key(up_name)][0]
    return mapping


def ground_steps(task: GroundTask, raw: RawPlan, start: int,
                 goal: tuple[int, int]) -> tuple[GroundSkill, ...]:
    """Map the plan's actions to the task's ground skills and replay it from `start`."""
    spec = task.spec
    skills = _name_map({name for name, _ in raw.actions}, {s.name for s in spec.skills})
    objects = _name_map({o for _, args in raw.actions for o in args},
                        {o.name for o in spec.objects})
    steps = []
    state = start
    for k, (name, args) in enumerate(raw.actions, start=1):
        label = f"{name}({', '.join(args)})"
        if name not in skills or any(o not in objects for o in args):
            raise ToolError(f"planner {raw.engine}: plan step {k} {label} names an action or "
                            "object the spec does not have")
        skill = task.skill(skills[name], tuple(objects[o] for o in args))
        if skill is None:
            raise ToolError(f"planner {raw.engine}: plan step {k} {label} is not a ground skill "
                            "of the task")
        if not skill.applicable(state):
            raise ToolError(f"planner {raw.engine}: plan step {k} {skill.name} is not applicable "
                            f"in the ground task (state: {task.describe(state)})")
        state = skill.apply(state)
        steps.append(skill)
    goal_pos, goal_neg = goal
    if state & goal_pos != goal_pos or state & goal_neg:
        raise ToolError(f"planner {raw.engine}: the plan does not reach the goal in the ground "
                        f"task (final state: {task.describe(state)})")
    return tuple(steps)


def goal_masks(task: GroundTask, literals: tuple[Literal, ...]) -> tuple[int, int]:
    """(positive, negative) masks of ground literals; a static literal must already agree."""
    pos = neg = 0
    for lit in literals:
        bit = task.bit(lit.atom)
        if bit is True or bit is False:
            if bit != lit.positive:
                raise NoTreeError(f"the goal {lit} can never hold: {lit.atom} is static")
            continue
        if lit.positive:
            pos |= bit
        else:
            neg |= bit
    return pos, neg


def spec_from(task: GroundTask, start: int, goal: tuple[Literal, ...]) -> Spec:
    """The task's spec with `start` as its initial state and `goal` as its goal."""
    spec = task.spec
    initial: set[Atom] = set(task.static_true) | set(task.true_atoms(start))
    return dataclasses.replace(spec, initial=tuple(sorted(initial)), goal=tuple(goal))


def without_no_ops(spec: Spec) -> Spec:
    """The spec without skills that change nothing: no plan needs one, and PDDL planners
    refuse an action without an effect."""
    if all(skill.effects for skill in spec.skills):
        return spec
    return dataclasses.replace(spec, skills=tuple(s for s in spec.skills if s.effects))


def plan(task: GroundTask, *, engine: str = DEFAULT_ENGINE, timeout: float | None = None,
         start: int | None = None, goal: tuple[Literal, ...] | None = None,
         grace: float = GRACE_SECONDS) -> Plan:
    """A validated plan from `start` (default: the initial state) to `goal` (default: the
    spec's); `grace` as in `run_engine`."""
    from btsynth.domain.up_bridge import to_problem

    start = task.initial if start is None else start
    goal = task.spec.goal if goal is None else tuple(goal)
    spec = task.spec if start == task.initial and goal == task.spec.goal \
        else spec_from(task, start, goal)
    problem = to_problem(without_no_ops(spec))
    raw = run_engine(problem, engine, timeout, grace)
    check_result(raw, timeout)  # the planner, not our grounding, decides unsolvability
    steps = ground_steps(task, raw, start, goal_masks(task, goal))
    return Plan(engine, start, steps, raw.status == "SOLVED_OPTIMALLY", raw.seconds)
