"""Spec <-> unified_planning Problem.

`to_problem(spec)` builds a plain STRIPS problem (typed objects, boolean fluents,
instantaneous actions, initial state, goals; a `_` delete becomes a `forall` effect) any UP
planner engine can solve; durations,
costs, failures, contingencies and disturbances stay in the Spec. `from_problem` reads a UP
problem back into a Spec and refuses, by name, every feature btsynth does not model.

Conversions use UP's global environment (UP's compilers, the grounder among them, build
new actions there whatever environment a problem has), with its `error_used_name` flag off:
PDDL lets an object, a type and an action share a name, which UP refuses by default.
"""

from __future__ import annotations

import warnings
from collections import OrderedDict

from unified_planning.environment import Environment, get_environment
from unified_planning.model import Fluent, InstantaneousAction, Object, Problem, Variable
from unified_planning.model.fnode import FNode

from btsynth.domain.model import (
    ANY,
    EQUALITY,
    Atom,
    Literal,
    ObjectDecl,
    Parameter,
    Predicate,
    Skill,
    Spec,
    TypeDecl,
    Where,
    ancestry,
)
from btsynth.domain.names import node_id_of
from btsynth.errors import InputError, excerpt

ALLOWED_FEATURES = frozenset({"ACTION_BASED", "FLAT_TYPING", "HIERARCHICAL_TYPING",
                              "NEGATIVE_CONDITIONS", "EQUALITIES", "FORALL_EFFECTS"})

# UP problem-kind feature -> what a user calls it
FEATURE_NAMES = {
    "CONDITIONAL_EFFECTS": "conditional effects",
    "EXISTENTIAL_CONDITIONS": "existential quantifiers (exists)",
    "UNIVERSAL_CONDITIONS": "universal quantifiers (forall)",
    "FORALL_EFFECTS": "quantified effects (forall)",
    "DISJUNCTIVE_CONDITIONS": "disjunctive preconditions (or, imply)",
    "INT_FLUENTS": "numeric fluents", "REAL_FLUENTS": "numeric fluents",
    "NUMERIC_FLUENTS": "numeric fluents", "OBJECT_FLUENTS": "object fluents",
    "UNDEFINED_INITIAL_NUMERIC": "numeric fluents",
    "INCREASE_EFFECTS": "numeric effects (increase)",
    "DECREASE_EFFECTS": "numeric effects (decrease)",
    "CONTINUOUS_TIME": "durative actions", "DISCRETE_TIME": "durative actions",
    "ACTIONS_COST": "action costs (a numeric metric)", "FINAL_VALUE": "plan metrics",
    "MAKESPAN": "plan metrics", "PLAN_LENGTH": "plan metrics",
    "HIERARCHICAL": "hierarchical tasks (HTN)", "CONTINGENT": "contingent planning",
    "PROCESSES": "processes", "EVENTS": "events",
    "TIMED_EFFECTS": "timed initial literals", "TIMED_GOALS": "timed goals",
    "FLUENTS_IN_BOOLEAN_ASSIGNMENTS": "effects that assign the value of another fluent",
    "STATIC_FLUENTS_IN_BOOLEAN_ASSIGNMENTS": "effects that assign the value of another fluent",
}


def planning_environment() -> Environment:
    """UP's global environment, set to accept one name for different kinds of things."""
    environment = get_environment()
    environment.error_used_name = False
    return environment


def to_problem(spec: Spec, environment: Environment | None = None) -> Problem:
    """The spec as a unified_planning Problem (STRIPS, typed, negative preconditions, =)."""
    env = environment or planning_environment()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # UP warns about each name used twice
        return _build_problem(spec, env)


def _build_problem(spec: Spec, env: Environment) -> Problem:
    types = _user_types(spec, env)
    objects = {o.name: Object(o.name, types[o.type], env) for o in spec.objects}
    problem = Problem(spec.problem or spec.domain, env)
    for t in spec.types:
        problem._add_user_type(types[t.name])
    fluents = {}
    for p in spec.predicates:
        signature = OrderedDict((q.name, types[q.type]) for q in p.parameters)
        fluents[p.name] = Fluent(p.name, env.type_manager.BoolType(), signature, env)
        problem.add_fluent(fluents[p.name], default_initial_value=False)
    problem.add_objects([objects[o.name] for o in spec.objects])
    for skill in spec.skills:
        problem.add_action(_action(skill, types, objects, fluents, env))
    for atom in spec.initial:
        problem.set_initial_value(fluents[atom.predicate](*(objects[a] for a in atom.args)), True)
    for literal in spec.goal:
        problem.add_goal(_expression(literal, {}, objects, fluents, env))
    return problem


def up_type_names(spec: Spec) -> dict[str, str]:
    """Spec type name -> UP type name. PDDL's `object` is the root of every type; a spec
    type called `object` that is not that root (docs/design.md §3's example has `location` beside
    it) gets another name, or PDDL would make every location an `object` too."""
    names = {t.name: t.name for t in spec.types}
    roots = [t.name for t in spec.types if t.parent is None]
    if "object" in names and roots != ["object"]:
        candidate, n = "object_type", 1
        while candidate in names:
            candidate, n = f"object_type_{n}", n + 1
        names["object"] = candidate
    return names


def _user_types(spec: Spec, env: Environment) -> dict:
    """UP user types, parents first (a spec's type tree has no cycle: its reader refuses one)."""
    declared = {t.name: t.parent for t in spec.types}
    up_names = up_type_names(spec)
    types: dict = {}
    for t in spec.types:
        for name in reversed(ancestry(t.name, declared)):
            if name not in types:
                parent = declared[name]
                types[name] = env.type_manager.UserType(up_names[name],
                                                        types[parent] if parent else None)
    return types


def _action(skill: Skill, types, objects, fluents, env) -> InstantaneousAction:
    action = InstantaneousAction(
        skill.name, OrderedDict((p.name, types[p.type]) for p in skill.parameters), _env=env)
    params = {p.name: action.parameter(p.name) for p in skill.parameters}
    for literal in skill.preconditions:
        action.add_precondition(_expression(literal, params, objects, fluents, env))
    for literal in skill.effects:
        atom = literal.atom
        fluent = fluents[atom.predicate]
        variables = [Variable(_free_name(fluent.signature[i].name, skill), fluent.signature[i].type,
                              env)
                     for i, a in enumerate(atom.args) if a == ANY]
        quantified = iter(variables)
        args = [next(quantified) if a == ANY else params.get(a) or objects[a]
                for a in atom.args]
        action.add_effect(fluent(*args), literal.positive, forall=variables)
    return action


def _free_name(name: str, skill: Skill) -> str:
    """A name for a quantified variable that no parameter of the skill has."""
    taken = {p.name for p in skill.parameters}
    candidate, n = name, 1
    while candidate in taken:
        candidate, n = f"{name}_{n}", n + 1
    return candidate


def _expression(literal: Literal, params, objects, fluents, env) -> FNode:
    em = env.expression_manager
    args = [params[a] if a in params else objects[a] for a in literal.atom.args]
    if literal.atom.predicate == EQUALITY:
        expression = em.Equals(*(em.auto_promote(a)[0] for a in args))
    else:
        expression = fluents[literal.atom.predicate](*args)
    return expression if literal.positive else em.Not(expression)


# ---------------------------------------------------------------- UP Problem -> Spec


# features unified-planning adds along with another one (time, along with timed initial
# literals or durative actions): the other one is what the user wrote and is named first
IMPLIED_FEATURES = frozenset({"CONTINUOUS_TIME", "DISCRETE_TIME"})


def not_supported(feature: str) -> str:
    """`numeric fluents are not supported`, `contingent planning is not supported`."""
    singular = feature.split(" (")[0].endswith(("ing", "ADL"))
    return f"{feature} {'is' if singular else 'are'} not supported"


def check_kind(problem: Problem, file: str, locate_feature=None) -> None:
    """Refuse, by name, every problem feature outside STRIPS + typing + negation + equality."""
    refused = sorted(set(problem.kind.features) - ALLOWED_FEATURES,
                     key=lambda feature: (feature not in FEATURE_NAMES,
                                          feature in IMPLIED_FEATURES, feature))
    if refused:
        feature = refused[0]
        name = FEATURE_NAMES.get(feature, feature.lower().replace("_", " "))
        where = locate_feature(feature) if locate_feature else None
        raise InputError(f"{not_supported(name)} (btsynth reads STRIPS with :typing,"
                         f" :negative-preconditions, :equality and constants)",
                         where.file if where else file, where.line if where else None)


def from_problem(problem: Problem, source: str, domain: str | None = None, locate=None,
                 locate_feature=None) -> Spec:
    """A UP problem as a Spec.

    `locate(kind, name)` -> Where | None gives items (kind "action", "predicate", "goal")
    their file position; `locate_feature(feature)` -> Where | None places a refused feature.
    """
    check_kind(problem, source, locate_feature)
    where = locate or (lambda kind, name: None)
    types = tuple(TypeDecl(t.name, t.father.name if t.father else None)
                  for t in problem.user_types)
    objects = tuple(ObjectDecl(o.name, o.type.name) for o in problem.all_objects)
    predicates = tuple(_predicate(f, where("predicate", f.name), source) for f in problem.fluents)
    skills = tuple(_skill(a, where("action", a.name), source) for a in problem.actions)
    initial = tuple(sorted(_atom(k, source, None) for k, v in
                           problem.explicit_initial_values.items() if v.is_true()))
    goal = tuple(_literals(g, source, where("goal", "")) for g in problem.goals)
    if not any(goal):
        place = where("goal", "")
        raise InputError("expected at least one literal in the goal, found none",
                         place.file if place else source, place.line if place else None)
    return Spec(domain=domain or problem.name, source=source, types=types, objects=objects,
                predicates=predicates, skills=skills, initial=initial,
                goal=tuple(lit for part in goal for lit in part), problem=problem.name)


def _predicate(fluent: Fluent, where: Where | None, source: str) -> Predicate:
    if not fluent.type.is_bool_type():
        raise InputError(f"fluent '{fluent.name}' is not boolean: numeric and object fluents"
                         f" are not supported", source, where.line if where else None)
    params = tuple(Parameter(p.name, p.type.name) for p in fluent.signature)
    return Predicate(fluent.name, params, node_id_of(fluent.name), where=where)


def _skill(action, where: Where | None, source: str) -> Skill:
    line = where.line if where else None
    if not isinstance(action, InstantaneousAction):
        raise InputError(f"action '{action.name}' is not instantaneous: durative actions are"
                         f" not supported", source, line)
    params = tuple(Parameter(p.name, p.type.name) for p in action.parameters)
    shadowed = {p.name for p in params} & _constants(action)
    if shadowed:
        raise InputError(f"action '{action.name}' has a parameter and a constant both named"
                         f" '{sorted(shadowed)[0]}'; rename the parameter", source, line)
    pre = tuple(lit for c in action.preconditions for lit in _literals(c, source, where))
    effects = []
    for effect in action.effects:
        if effect.is_conditional():
            raise InputError(f"conditional effects are not supported (action"
                             f" '{action.name}')", source, line)
        if effect.is_forall():
            effects.append(_forall_delete(action.name, effect, source, where))
            continue
        if not effect.is_assignment() or not effect.value.is_bool_constant():
            raise InputError(f"only add and delete effects are supported; action"
                             f" '{action.name}' has '{excerpt(str(effect))}'", source, line)
        effects.append(Literal(_atom(effect.fluent, source, where), effect.value.is_true(),
                               where=where))
    added = {lit.atom for lit in effects if lit.positive}
    for literal in effects:
        if not literal.positive and literal.atom in added:
            raise InputError(f"the effects of action '{action.name}' both add and delete"
                             f" '{literal.atom}'", source, line)
    return Skill(action.name, params, pre, tuple(effects), node_id_of(action.name), where=where)


def _forall_delete(action: str, effect, source: str, where: Where | None) -> Literal:
    """`(forall (?y - t) (not (p ?x ?y)))` -> `not p(x, _)`: each quantified variable is one
    argument, of the predicate parameter's own type (anything else has no `_` form)."""
    line = where.line if where else None
    source = where.file if where else source  # the action's own file (the domain file)
    if not effect.is_assignment() or not effect.value.is_false():
        raise InputError(f"only deletes may be quantified (forall (...) (not ...)); action"
                         f" '{action}' has '{effect}'", source, line)
    fluent = effect.fluent.fluent()
    variables = {v.name: v for v in effect.forall}
    args: list[str] = []
    for position, arg in enumerate(effect.fluent.args):
        if arg.is_variable_exp() and arg.variable().name in variables:
            variable = variables.pop(arg.variable().name)
            formal = fluent.signature[position]
            if variable.type != formal.type:
                raise InputError(f"forall over ?{variable.name} - {variable.type} in action"
                                 f" '{action}': only a variable of the predicate's own type"
                                 f" '{formal.type}' is supported", source, line)
            args.append(ANY)
        else:
            args.append(_argument(arg, source, where))
    if variables:
        raise InputError(f"forall variable ?{sorted(variables)[0]} of action '{action}' must"
                         f" be an argument of the deleted atom, once", source, line)
    return Literal(Atom(fluent.name, tuple(args)), False, where=where)


def _literals(expression: FNode, source: str, where: Where | None) -> tuple[Literal, ...]:
    """A conjunction of literals, flattened."""
    if expression.is_and():
        return tuple(lit for arg in expression.args for lit in _literals(arg, source, where))
    if expression.is_true():
        return ()
    positive = True
    if expression.is_not():
        positive, expression = False, expression.arg(0)
    if expression.is_equals():
        atom = Atom(EQUALITY, tuple(_argument(a, source, where) for a in expression.args))
    elif expression.is_fluent_exp():
        atom = _atom(expression, source, where)
    else:
        raise InputError(f"expected a conjunction of literals, found '{excerpt(str(expression))}'"
                         f" (disjunctions, quantifiers and nested formulas are not supported)",
                         source, where.line if where else None)
    return (Literal(atom, positive, where=where),)


def _atom(expression: FNode, source: str, where: Where | None) -> Atom:
    return Atom(expression.fluent().name,
                tuple(_argument(a, source, where) for a in expression.args))


def _argument(expression: FNode, source: str, where: Where | None) -> str:
    if expression.is_parameter_exp():
        return expression.parameter().name
    if expression.is_object_exp():
        return expression.object().name
    raise InputError(f"expected a parameter or an object as argument, "
                     f"found '{excerpt(str(expression))}'",
                     source, where.line if where else None)


def _constants(action) -> set[str]:
    """Names of the objects (PDDL constants) an action's formulas mention."""
    found: set[str] = set()
    stack = list(action.preconditions)
    for effect in action.effects:
        stack += [effect.fluent, effect.value, effect.condition]
    while stack:
        expression = stack.pop()
        if expression.is_object_exp():
            found.add(expression.object().name)
        stack.extend(expression.args)
    return found
