"""What `btsynth run` calls at a tree's leaves: the symbolic world, or a user's skills module.

A skills module (written by hand, or started from `btsynth scaffold`) holds
- one function per predicate, named as the predicate (`-` becomes `_`, a Python keyword gets
  a trailing `_`), taking the predicate's parameters in the spec's order and returning a bool;
- one class per skill, named as the skill's node ID (`MoveTo`), with the methods
  `start(...)`, `running(...)` and `halt(...)`, each taking the skill's parameters in the
  spec's order. `start` and `running` return "RUNNING", "SUCCESS" or "FAILURE"; `halt`
  returns nothing. One instance is made per action node of the tree, before the first tick.

The sim hook: a module with a module-level name `sim` gets, before the first tick, a
`SimWorld` of the spec assigned to it; the scaffold's stubs delegate to it
(`return sim.start(self, "MoveTo", from_, to)`), so a fresh scaffold runs in the spec's
symbolic world until its stubs are replaced by calls to the robot.
"""

from __future__ import annotations

import importlib.util
import inspect
import keyword
import random
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

from btsynth.bt.nodes import Status
from btsynth.common import Disturbances, Failures, Start
from btsynth.domain.model import Atom, Predicate, Skill, Spec
from btsynth.errors import InputError
from btsynth.sim.montecarlo import disturbance_weights, draw_disturbance
from btsynth.sim.outcomes import Probabilities, draw_index, outcome_names, outcome_weights
from btsynth.task.ground import GroundTask
from btsynth.task.regime import Regime

RUNNING, SUCCESS, FAILURE = (s.name for s in (Status.RUNNING, Status.SUCCESS, Status.FAILURE))
STATUSES = (RUNNING, SUCCESS, FAILURE)
SIM_HOOK = "sim"  # the module-level name a skills module exposes for the sim hook
SKILL_METHODS = ("start", "running", "halt")
RESERVED = ("self", SIM_HOOK, RUNNING, SUCCESS, FAILURE)  # names a parameter cannot take


def python_name(name: str, reserved: tuple[str, ...] = ()) -> str:
    """A spec name as a Python identifier: `pick-up` -> `pick_up`, `from` -> `from_` (so
    is a name in `reserved`)."""
    text = name.replace("-", "_")
    return f"{text}_" if keyword.iskeyword(text) or text in reserved else text


GOOD_WEATHER = Regime(Start.INIT, Failures.NONE, Disturbances.NONE)


class SimWorld:
    """The spec's symbolic world, for skills not yet wired to a robot.

    Conditions read the world state; a skill of duration d returns RUNNING on d calls and
    completes on the next, with one of its outcomes, or fails without effect when its
    preconditions do not hold at start or at completion; a halted skill loses its progress.
    `owner` is the object that runs the skill (one per action node): it keys the progress.
    The regime says which outcomes exist and whether disturbances fire after a RUNNING tick
    (`after_tick`); outcomes and disturbances are drawn from `random.Random(seed)` in the
    order `simulate` draws them, so a run is the one `simulate --runs 1` gives for the seed.
    The run starts from the initial state whatever the regime's start.
    """

    def __init__(self, task: GroundTask, regime: Regime = GOOD_WEATHER, seed: int = 0,
                 probabilities: Probabilities = Probabilities()):
        self.task = task
        self.regime = regime
        self.probabilities = probabilities
        self.state = task.initial
        self._rng = random.Random(seed)
        self._disturbance_weights = disturbance_weights(task, probabilities)
        self._progress: dict[int, int] = {}

    def holds(self, predicate: str, *args: str) -> bool:
        return self.task.holds(Atom(predicate, tuple(args)), self.state)

    def start(self, owner: object, skill: str, *args: str) -> str:
        ground = self.task.skill(skill, tuple(args))
        if ground is None or not ground.applicable(self.state):
            return FAILURE
        if ground.duration <= 0:
            return self._complete(owner, skill, args)
        self._progress[id(owner)] = 1
        return RUNNING

    def running(self, owner: object, skill: str, *args: str) -> str:
        done = self._progress.get(id(owner), 0)
        ground = self.task.skill(skill, tuple(args))
        if ground is not None and done < ground.duration:
            self._progress[id(owner)] = done + 1
            return RUNNING
        return self._complete(owner, skill, args)

    def halt(self, owner: object, skill: str, *args: str) -> None:
        self._progress.pop(id(owner), None)

    def after_tick(self, status: str) -> None:
        """Between two ticks: at most one applicable disturbance fires after a RUNNING tick."""
        if status != RUNNING or not self.regime.with_disturbances:
            return
        fired = draw_disturbance(self.task, self._rng, self._disturbance_weights, self.state)
        if fired is not None:
            self.state = self.task.disturbances[fired].apply(self.state)

    def _complete(self, owner: object, skill: str, args: tuple[str, ...]) -> str:
        self._progress.pop(id(owner), None)
        ground = self.task.skill(skill, args)
        if ground is None or not ground.applicable(self.state):
            return FAILURE
        names = outcome_names(ground, self.regime.failures)
        k = draw_index(self._rng, outcome_weights(ground, names, self.probabilities)) \
            if len(names) > 1 else 0
        if k == 0:
            self.state = ground.apply(self.state)
            return SUCCESS
        if k - 1 < len(ground.failures):
            self.state = ground.failures[k - 1].apply(self.state)
        return FAILURE


@dataclass(frozen=True)
class Binding:
    """Where conditions and skills come from: `condition(predicate)` gives a function of the
    predicate's arguments returning a bool; `skill(skill)` gives a class to instantiate once
    per action node. `origin` names the binding in messages."""

    origin: str
    condition: Callable[[Predicate], Callable[..., object]]
    skill: Callable[[Skill], type]
    after_tick: Callable[[str], None] = lambda status: None  # called with the root status


def sim_binding(world: SimWorld) -> Binding:
    """The symbolic world itself (what the sim hook gives a fresh scaffold)."""

    def condition(predicate: Predicate) -> Callable[..., object]:
        return lambda *args: world.holds(predicate.name, *args)

    def skill(spec_skill: Skill) -> type:
        name = spec_skill.name

        class SimSkill:
            def start(self, *args: str) -> str:
                return world.start(self, name, *args)

            def running(self, *args: str) -> str:
                return world.running(self, name, *args)

            def halt(self, *args: str) -> None:
                world.halt(self, name, *args)
        return SimSkill
    return Binding("the symbolic world", condition, skill, world.after_tick)


def load_module(path: str) -> ModuleType:
    """Import a skills module from its file; InputError (with the line) if that fails."""
    file = Path(path)
    if not file.is_file():
        raise InputError("no such skills module", path)
    module_name = "btsynth_user_skills"
    loader_spec = importlib.util.spec_from_file_location(module_name, file)
    if loader_spec is None or loader_spec.loader is None:
        raise InputError("cannot import this file as a Python module", path)
    module = importlib.util.module_from_spec(loader_spec)
    sys.modules[module_name] = module  # while it runs (dataclasses look it up)
    try:
        loader_spec.loader.exec_module(module)
    except SyntaxError as error:
        raise InputError(f"syntax error: {error.msg}", path, error.lineno) from None
    except Exception as error:  # the user's module-level code failed
        raise InputError(f"importing the skills module raised {type(error).__name__}: "
                         f"{error}", path, _line_in(error, file)) from None
    finally:
        sys.modules.pop(module_name, None)
    return module


def _line_in(error: BaseException, file: Path) -> int | None:
    line = None
    for frame in inspect.getinnerframes(error.__traceback__) if error.__traceback__ else ():
        if Path(frame.filename).resolve() == file.resolve():
            line = frame.lineno
    return line


def module_binding(module: ModuleType, path: str, spec: Spec, world: SimWorld,
                   predicates: tuple[Predicate, ...], skills: tuple[Skill, ...]) -> Binding:
    """A user's skills module, checked before the first tick: every predicate in
    `predicates` is a function and every skill in `skills` a class with start / running /
    halt, each taking the spec's parameters (InputError naming the one that is not). The
    sim hook, if the module has one, is given `world`."""
    if hasattr(module, SIM_HOOK):
        setattr(module, SIM_HOOK, world)
    functions = {p.name: _function(module, path, p) for p in predicates}
    classes = {s.name: _skill_class(module, path, s) for s in skills}

    def condition(predicate: Predicate) -> Callable[..., object]:
        return functions[predicate.name]

    def skill(spec_skill: Skill) -> type:
        return classes[spec_skill.name]
    return Binding(path, condition, skill, world.after_tick)


def function_name(predicate: Predicate) -> str:
    """The name of a predicate's function in a skills module."""
    return python_name(predicate.name, RESERVED)


def _function(module: ModuleType, path: str, predicate: Predicate) -> Callable[..., object]:
    name = function_name(predicate)
    function = getattr(module, name, None)
    params = ", ".join(p.name for p in predicate.parameters)
    if not callable(function):
        raise InputError(f"predicate {predicate.name}: expected a function {name}({params}) "
                         f"returning a bool, found {_found(function)}", path)
    _check_arity(function, len(predicate.parameters), f"predicate {predicate.name}: {name}",
                 params, path)
    return function


def _skill_class(module: ModuleType, path: str, skill: Skill) -> type:
    found = getattr(module, skill.node_id, None)
    params = ", ".join(p.name for p in skill.parameters)
    if not inspect.isclass(found):
        raise InputError(f"skill {skill.name}: expected a class {skill.node_id} with "
                         f"start/running/halt({params}), found {_found(found)}", path)
    for method in SKILL_METHODS:
        function = getattr(found, method, None)
        if not callable(function):
            raise InputError(f"skill {skill.name}: class {skill.node_id} has no method "
                             f"{method}({params})", path, _line_of(found))
        _check_arity(function, len(skill.parameters) + 1,
                     f"skill {skill.name}: {skill.node_id}.{method}", f"self, {params}"
                     if params else "self", path)
    return found


def _found(value: object) -> str:
    return "nothing of that name" if value is None else f"a {type(value).__name__}"


def _line_of(value: object) -> int | None:
    try:
        return inspect.getsourcelines(value)[1]  # type: ignore[arg-type]
    except (OSError, TypeError):
        return None


def _check_arity(function: Callable[..., object], count: int, what: str, params: str,
                 path: str) -> None:
    """InputError unless `function` can be called with `count` positional arguments."""
    try:
        signature = inspect.signature(function)
    except (TypeError, ValueError):
        return  # a builtin or C function: nothing to check before calling it
    try:
        signature.bind(*range(count))
    except TypeError:
        raise InputError(f"{what}{signature} does not take ({params}) as the spec says",
                         path, _line_of(function)) from None
