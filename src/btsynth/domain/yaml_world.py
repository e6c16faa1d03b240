"""The world part of a YAML spec: types, objects, predicates, initial state and goal."""

from __future__ import annotations

from btsynth import limits
from btsynth.domain import yaml_fields as f
from btsynth.domain.atoms import parse_literals
from btsynth.domain.model import Atom, Literal, ObjectDecl, Predicate, TypeDecl, Where, ancestry
from btsynth.domain.names import check_name, node_id_of
from btsynth.domain.vocabulary import Vocabulary
from btsynth.domain.yaml_tree import MAPPING, YNode
from btsynth.errors import InputError

# the expected forms, shown in the first error about a wrong one
TYPES_EXAMPLE = "[location, object]"
OBJECTS_EXAMPLE = "{location: [kitchen, hall], object: [box]}"
PREDICATES_EXAMPLE = "robot_at: {l: location}"


def read_types(node: YNode | None, objects_node: YNode | None) -> tuple[TypeDecl, ...]:
    """`[a, b]`, `[a, {b: a}]` or `{a: null, b: a}`; absent: the types the objects use."""
    if node is None:
        return tuple(TypeDecl(check_name(key, "type", key_node.where))
                     for key, key_node, _ in f.mapping_or_empty(objects_node, "objects"))
    declared: list[tuple[str, str | None, Where]] = []
    if node.kind == MAPPING:
        entries = node.entries
    else:
        entries = ()
        for item in f.list_or_empty(node, "types", TYPES_EXAMPLE):
            if item.kind == MAPPING:
                entries += item.entries
            else:
                declared.append((f.name(item, "type"), None, item.where))
    for key, key_node, value in entries:
        parent = None if value.is_null else f.name(value, f"the parent type of '{key}'")
        declared.append((check_name(key, "type", key_node.where), parent, key_node.where))
    return _checked_types(declared)


def _checked_types(declared: list[tuple[str, str | None, Where]]) -> tuple[TypeDecl, ...]:
    seen: dict[str, int] = {}
    for type_name, _, where in declared:
        if type_name in seen:
            raise InputError(f"type '{type_name}' declared twice (first at line"
                             f" {seen[type_name]})", where.file, where.line)
        seen[type_name] = where.line
    parents = {t: p for t, p, _ in declared}
    for type_name, parent, where in declared:
        if parent is not None and parent not in parents:
            raise InputError(f"unknown parent type '{parent}' of type '{type_name}'; expected"
                             f" one of: {', '.join(sorted(parents))}", where.file, where.line)
        chain = ancestry(type_name, parents)
        if len(chain) > 1 and chain[-1] == type_name:
            raise InputError(f"type '{type_name}' is its own ancestor ({' -> '.join(chain)})",
                             where.file, where.line)
    return tuple(TypeDecl(t, p) for t, p, _ in declared)


def read_objects(node: YNode | None, types: tuple[TypeDecl, ...]) -> tuple[ObjectDecl, ...]:
    """`{type: [name, ...]}`; an object belongs to one type."""
    vocabulary = Vocabulary(types, (), ())
    objects: list[ObjectDecl] = []
    first: dict[str, int] = {}
    for type_name, key_node, value in f.mapping_or_empty(node, "objects", OBJECTS_EXAMPLE):
        vocabulary.check_type(type_name, "objects", key_node.where)
        for object_name, where in f.names(value, f"object of type '{type_name}'"):
            if object_name in first:
                raise InputError(f"object '{object_name}' declared twice (first at line"
                                 f" {first[object_name]})", where.file, where.line)
            first[object_name] = where.line
            objects.append(ObjectDecl(object_name, type_name))
            if len(objects) > limits.MAX_OBJECTS:
                raise InputError(f"more than {limits.MAX_OBJECTS:,} objects: the reading limit "
                                 f"on objects", where.file, where.line)
    return tuple(objects)


_PREDICATE_LONG_KEYS = ("parameters", "node_id")


def read_predicates(node: YNode, vocabulary: Vocabulary) -> tuple[Predicate, ...]:
    """`name: {param: type}`, or `name: {parameters: {param: type}, node_id: Id}`."""
    predicates = []
    for key, key_node, value in f.expect_mapping(node, "predicates",
                                                 PREDICATES_EXAMPLE).entries:
        check_name(key, "predicate", key_node.where)
        what = f"predicate '{key}'"
        body: YNode | None = value
        node_id = node_id_of(key)
        if value.kind == MAPPING and value.entries and \
                all(k in _PREDICATE_LONG_KEYS for k in value.keys()):
            body = value.get("parameters")
            if value.get("node_id") is not None:
                node_id = f.text(value.at("node_id"), f"the node_id of {what}")
        params = f.parameters(body, what, vocabulary.check_type)
        predicates.append(Predicate(key, params, node_id, where=key_node.where))
    return tuple(predicates)


def read_initial(node: YNode, vocabulary: Vocabulary) -> tuple[Atom, ...]:
    atoms = set()
    for literal in parse_literals(node, "initial"):
        vocabulary.check_literal(literal, (), "initial", allow_equality=False)
        if not literal.positive:
            where = literal.where
            raise InputError(f"expected only true atoms in initial (the closed world makes"
                             f" every other atom false), found '{literal}'",
                             where.file if where else None, where.line if where else None)
        atoms.add(literal.atom)
        if len(atoms) > limits.MAX_INITIAL_FACTS:
            where = literal.where
            raise InputError(f"more than {limits.MAX_INITIAL_FACTS:,} initial facts: the "
                             f"reading limit on initial facts", where.file if where else None,
                             where.line if where else None)
    return tuple(sorted(atoms))


def read_ground_literals(node: YNode | None, what: str, vocabulary: Vocabulary,
                         required: bool) -> tuple[Literal, ...]:
    literals = unique(parse_literals(node, what))
    for literal in literals:
        vocabulary.check_literal(literal, (), what, allow_equality=False)
    if required and not literals:
        where = node.where if node is not None else None
        raise InputError(f"expected at least one literal in {what}, found none",
                         where.file if where else None, where.line if where else None)
    _check_consistent(literals, what)
    return literals


def unique(literals: tuple[Literal, ...]) -> tuple[Literal, ...]:
    """The literals without repeats, in their first order."""
    seen: set[Literal] = set()
    result = []
    for literal in literals:
        if literal not in seen:
            seen.add(literal)
            result.append(literal)
    return tuple(result)


def _check_consistent(literals: tuple[Literal, ...], what: str) -> None:
    positive = {lit.atom for lit in literals if lit.positive}
    for literal in literals:
        if not literal.positive and literal.atom in positive:
            raise InputError(f"{what} asks for both '{literal.atom}' and '{literal}'",
                             literal.where.file if literal.where else None,
                             literal.where.line if literal.where else None)
