"""What a spec's literals may mention: types (with subtypes), objects, predicates.

Both loaders check every literal against a `Vocabulary`: a lifted literal's arguments are the
skill's parameter names or object names (constants; a parameter shadows an object of the
same name), a ground literal's are object names; each argument's type must be the predicate
parameter's type or one of its subtypes.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from btsynth.domain.model import (
    ANY,
    EQUALITY,
    Literal,
    ObjectDecl,
    Parameter,
    Predicate,
    TypeDecl,
    Where,
    ancestry,
)
from btsynth.errors import InputError


@dataclass(frozen=True)
class Vocabulary:
    types: tuple[TypeDecl, ...]
    objects: tuple[ObjectDecl, ...]
    predicates: tuple[Predicate, ...]

    def type_names(self) -> frozenset[str]:
        return frozenset(t.name for t in self.types)

    @cached_property
    def parents(self) -> dict[str, str | None]:
        return {t.name: t.parent for t in self.types}

    def is_subtype(self, sub: str, sup: str) -> bool:
        return sup in ancestry(sub, self.parents)

    def object_type(self, name: str) -> str | None:
        for o in self.objects:
            if o.name == name:
                return o.type
        return None

    def objects_of(self, type_name: str) -> tuple[str, ...]:
        """Objects of the type or of a subtype, in declaration order."""
        return tuple(o.name for o in self.objects if self.is_subtype(o.type, type_name))

    def find_predicate(self, name: str) -> Predicate | None:
        for p in self.predicates:
            if p.name == name:
                return p
        return None

    def check_type(self, type_name: str, what: str, where: Where | None) -> str:
        if type_name not in self.type_names():
            known = ", ".join(sorted(self.type_names())) or "none declared"
            raise InputError(f"unknown type '{type_name}' for {what}; expected one of: {known}",
                             *_at(where))
        return type_name

    def check_literal(self, literal: Literal, parameters: tuple[Parameter, ...], what: str,
                      allow_equality: bool, allow_any: bool = False) -> Literal:
        """`literal` if its predicate exists, arity matches and every argument fits.

        `allow_any`: a delete may have `_` arguments (every object of the parameter's type)."""
        where = literal.where
        atom = literal.atom
        if ANY in atom.args and not (allow_any and not literal.positive):
            found = f"the add '{literal}'" if allow_any else f"'{literal}'"
            raise InputError(f"'_' (every object) is only allowed in deletes, like"
                             f" 'not near(r, _)'; found {found} in {what}", *_at(where))
        if atom.predicate == EQUALITY:
            if not allow_equality:
                raise InputError(f"equality '{literal}' is only allowed in preconditions;"
                                 f" found in {what}", *_at(where))
            for arg in atom.args:
                self._argument_type(arg, parameters, literal, what)
            return literal
        predicate = self.find_predicate(atom.predicate)
        if predicate is None:
            known = ", ".join(p.name for p in self.predicates) or "none declared"
            raise InputError(f"unknown predicate '{atom.predicate}' in {what}; expected one of:"
                             f" {known}", *_at(where))
        if len(atom.args) != len(predicate.parameters):
            raise InputError(f"wrong arity in '{literal}' ({what}): {predicate.name} takes"
                             f" {len(predicate.parameters)} argument(s)"
                             f" ({_signature(predicate)}), found {len(atom.args)}", *_at(where))
        for arg, formal in zip(atom.args, predicate.parameters, strict=True):
            if arg == ANY:
                continue
            actual = self._argument_type(arg, parameters, literal, what)
            if not self.is_subtype(actual, formal.type):
                raise InputError(f"argument '{arg}' of '{literal}' ({what}) has type '{actual}';"
                                 f" expected type '{formal.type}' for parameter '{formal.name}'"
                                 f" of {predicate.name}", *_at(where))
        return literal

    def _argument_type(self, arg: str, parameters: tuple[Parameter, ...], literal: Literal,
                       what: str) -> str:
        for p in parameters:
            if p.name == arg:
                return p.type
        object_type = self.object_type(arg)
        if object_type is not None:
            return object_type
        if parameters:
            names = ", ".join(p.name for p in parameters)
            expected = f"a parameter ({names}) or an object"
            kind = "parameter or object"
        else:
            expected = "an object"
            kind = "object"
        raise InputError(f"unknown {kind} '{arg}' in '{literal}' ({what}); expected {expected}",
                         *_at(literal.where))


def _at(where: Where | None) -> tuple[str | None, int | None, int | None]:
    return (where.file, where.line, where.column or None) if where else (None, None, None)


def _signature(predicate: Predicate) -> str:
    return ", ".join(f"{p.name}: {p.type}" for p in predicate.parameters) or "none"
