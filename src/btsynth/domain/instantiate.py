"""Instantiating lifted skills and disturbances over typed objects (the first half of
grounding; `btsynth.task.ground` numbers atoms, folds statics and prunes by reachability).

Two parameters may take the same object. A delete with `_` arguments is expanded over every
object of the predicate parameter's type. Preconditions on static predicates (no skill,
failure or disturbance changes them) and equality literals are decided during enumeration,
as soon as their arguments are bound, so impossible instances are never built.
"""

from __future__ import annotations

import itertools
import time
from typing import NamedTuple

from btsynth.domain.model import ANY, EQUALITY, Atom, Literal, Parameter, Spec
from btsynth.domain.vocabulary import Vocabulary
from btsynth.errors import LimitReached
from btsynth.limits import MAX_INSTANCES


class GroundEffects(NamedTuple):
    add: tuple[Atom, ...]
    delete: tuple[Atom, ...]


class Instance(NamedTuple):
    """One ground skill or disturbance before atoms are numbered."""

    order: int  # index of the lifted skill (or disturbance) in the spec
    name: str
    args: tuple[str, ...]
    pre_pos: tuple[Atom, ...]  # fluent-predicate preconditions only
    pre_neg: tuple[Atom, ...]
    effects: GroundEffects
    failures: tuple[GroundEffects, ...] = ()  # one per declared failure, in order


def static_predicates(spec: Spec) -> frozenset[str]:
    """Predicates that no skill, failure outcome or disturbance changes."""
    changed = {lit.atom.predicate for s in spec.skills for lit in s.effects}
    changed |= {lit.atom.predicate for s in spec.skills for f in s.failures for lit in f.effects}
    changed |= {lit.atom.predicate for d in spec.disturbances for lit in d.effects}
    return frozenset(p.name for p in spec.predicates) - changed


def instantiate_skills(spec: Spec, deadline: float | None = None) -> tuple[Instance, ...]:
    """Every ground instance of every skill; LimitReached at `deadline` (time.monotonic())."""
    statics, initial = static_predicates(spec), frozenset(spec.initial)
    vocabulary = _vocabulary(spec)
    return tuple(
        instance
        for order, skill in enumerate(spec.skills)
        for instance in _instances(order, skill.name, skill.parameters, skill.preconditions,
                                   skill.effects, tuple(f.effects for f in skill.failures),
                                   vocabulary, statics, initial, deadline))


def instantiate_disturbances(spec: Spec, deadline: float | None = None
                             ) -> tuple[Instance, ...]:
    statics, initial = static_predicates(spec), frozenset(spec.initial)
    vocabulary = _vocabulary(spec)
    return tuple(
        instance
        for order, d in enumerate(spec.disturbances)
        for instance in _instances(order, d.name, d.parameters, d.preconditions, d.effects, (),
                                   vocabulary, statics, initial, deadline))


def _vocabulary(spec: Spec) -> Vocabulary:
    return Vocabulary(spec.types, spec.objects, spec.predicates)


def _instances(order, name, parameters: tuple[Parameter, ...], preconditions, effects,
               failure_effects, vocabulary: Vocabulary, statics, initial,
               deadline: float | None = None):
    """Every binding whose static and equality preconditions hold, sorted by arguments."""
    names = [p.name for p in parameters]
    decided, fluent_pre = [], []
    for literal in preconditions:
        if literal.atom.predicate == EQUALITY or literal.atom.predicate in statics:
            decided.append(literal)
        else:
            fluent_pre.append(literal)
    checks: list[list[Literal]] = [[] for _ in range(len(names) + 1)]  # checks[k]: decidable
    # once k parameters are bound
    for literal in decided:
        bound_at = max((names.index(a) + 1 for a in literal.atom.args if a in names), default=0)
        checks[bound_at].append(literal)
    domains = [vocabulary.objects_of(p.type) for p in parameters]
    found: list[Instance] = []
    for count, binding in enumerate(_bindings(names, domains, checks, initial), 1):
        if len(found) == MAX_INSTANCES:
            raise _too_many(name, parameters, domains)
        if deadline is not None and not count & 0x3FF and time.monotonic() > deadline:
            raise LimitReached(f"limit reached: `timeout` ran out while grounding skill "
                               f"'{name}' (after {len(found):,} of its instances)", "timeout")
        pre = [(_ground(lit.atom, binding), lit.positive) for lit in fluent_pre]
        pos = tuple(sorted({a for a, positive in pre if positive}))
        neg = tuple(sorted({a for a, positive in pre if not positive}))
        if set(pos) & set(neg):
            continue  # asks for an atom and its negation: never applicable
        found.append(Instance(order, name, tuple(binding[n] for n in names), pos, neg,
                              _effects(effects, binding, vocabulary),
                              tuple(_effects(e, binding, vocabulary) for e in failure_effects)))
    return sorted(found, key=lambda i: i.args)


def _too_many(name: str, parameters: tuple[Parameter, ...], domains) -> LimitReached:
    bindings = 1
    for domain in domains:
        bindings *= len(domain)
    sizes = " x ".join(f"{len(d)} {p.type}" for p, d in zip(parameters, domains, strict=True))
    return LimitReached(f"grounding limit reached: '{name}' has more than {MAX_INSTANCES}"
                        f" ground instances ({bindings} bindings: {sizes}); use fewer objects"
                        f" or static preconditions that rule bindings out")


def _bindings(names, domains, checks, initial):
    """Depth-first enumeration of parameter bindings, checking decided literals early."""
    binding: dict[str, str] = {}
    if not all(_holds(lit, binding, initial) for lit in checks[0]):
        return

    def extend(depth: int):
        if depth == len(names):
            yield dict(binding)
            return
        for obj in domains[depth]:
            binding[names[depth]] = obj
            if all(_holds(lit, binding, initial) for lit in checks[depth + 1]):
                yield from extend(depth + 1)
        binding.pop(names[depth], None)

    yield from extend(0)


def _holds(literal: Literal, binding: dict[str, str], initial: frozenset[Atom]) -> bool:
    atom = _ground(literal.atom, binding)
    if atom.predicate == EQUALITY:
        value = atom.args[0] == atom.args[1]
    else:
        value = atom in initial
    return value == literal.positive


def _ground(atom: Atom, binding: dict[str, str]) -> Atom:
    return Atom(atom.predicate, tuple(binding.get(a, a) for a in atom.args))


def _effects(effects: tuple[Literal, ...], binding: dict[str, str],
             vocabulary: Vocabulary) -> GroundEffects:
    """Ground add and delete lists; when two parameters alias one object, or a `_` delete
    covers an added atom, the add wins (PDDL semantics: deletes first, then adds)."""
    add = {_ground(lit.atom, binding) for lit in effects if lit.positive}
    delete = {atom for lit in effects if not lit.positive
              for atom in expand_any(_ground(lit.atom, binding), vocabulary)} - add
    return GroundEffects(tuple(sorted(add)), tuple(sorted(delete)))


def expand_any(atom: Atom, vocabulary: Vocabulary) -> tuple[Atom, ...]:
    """The atom with every `_` argument replaced by each object of the parameter's type."""
    if ANY not in atom.args:
        return (atom,)
    predicate = vocabulary.find_predicate(atom.predicate)
    assert predicate is not None  # the readers checked every literal's predicate
    choices = [vocabulary.objects_of(formal.type) if arg == ANY else (arg,)
               for arg, formal in zip(atom.args, predicate.parameters, strict=True)]
    return tuple(Atom(atom.predicate, args) for args in itertools.product(*choices))
