"""The action part of a YAML spec: skills (with failures), disturbances, contingencies,
and the verify regime."""

from __future__ import annotations

from btsynth.common import Disturbances, Failures, Regime, Start, values
from btsynth.domain import yaml_fields as f
from btsynth.domain.atoms import parse_literals
from btsynth.domain.model import (
    Contingency,
    Disturbance,
    FailureMode,
    Literal,
    Parameter,
    Skill,
    Where,
)
from btsynth.domain.names import check_name, node_id_of
from btsynth.domain.vocabulary import Vocabulary
from btsynth.domain.yaml_tree import SCALAR, YNode
from btsynth.domain.yaml_world import read_ground_literals, unique
from btsynth.errors import InputError
from btsynth.limits import MAX_SKILL_COST, MAX_SKILL_DURATION

SKILL_KEYS = ("parameters", "preconditions", "effects", "duration", "cost", "failures", "node_id")
OVERLAY_SKILL_KEYS = ("duration", "cost", "failures", "node_id")
MAX_DURATION = MAX_SKILL_DURATION
MAX_COST = MAX_SKILL_COST
FAILURE_KEYS = ("name", "effects", "probability")
DISTURBANCE_KEYS = ("name", "parameters", "preconditions", "effects", "probability")
CONTINGENCY_KEYS = ("name", "when", "achieve")
# a `verify:` block's keys -> the Regime fields they set, and each field's values
VERIFY_FIELDS = {"from": "start", "failures": "failures", "disturbances": "disturbances"}
VERIFY_KEYS = tuple(VERIFY_FIELDS)
_VERIFY_VALUES = {"start": Start, "failures": Failures, "disturbances": Disturbances}


def read_skills(node: YNode, vocabulary: Vocabulary) -> tuple[Skill, ...]:
    skills = []
    for key, key_node, body in f.expect_mapping(node, "skills").entries:
        check_name(key, "skill", key_node.where)
        what = f"skill '{key}'"
        f.expect_mapping(body, what)
        f.check_keys(body, SKILL_KEYS, ("effects",), what)
        params = f.parameters(body.get("parameters"), what, vocabulary.check_type)
        pre = read_lifted(body.get("preconditions"), f"the preconditions of {what}", params,
                          vocabulary, allow_equality=True)
        effects = read_effects(body.get("effects"), f"the effects of {what}", params,
                               vocabulary, key_node.where)
        annotations = {"node_id": node_id_of(key),
                       **read_annotations(body, what, params, vocabulary)}
        skills.append(Skill(key, params, pre, effects, where=key_node.where, **annotations))
    return tuple(skills)


def read_annotations(body: YNode, what: str, params: tuple[Parameter, ...],
                     vocabulary: Vocabulary) -> dict:
    """duration, cost, failures and node_id of a skill, as Skill keyword arguments."""
    fields: dict = {}
    if body.get("duration") is not None:
        fields["duration"] = f.integer(body.at("duration"), f"the duration of {what}", 0,
                                       MAX_DURATION)
    if body.get("cost") is not None:
        fields["cost"] = f.number(body.at("cost"), f"the cost of {what}", 0.0, MAX_COST)
    if body.get("failures") is not None:
        fields["failures"] = read_failures(body.at("failures"), what, params, vocabulary)
    if body.get("node_id") is not None:
        fields["node_id"] = f.text(body.at("node_id"), f"the node_id of {what}")
    return fields


def read_failures(node: YNode, what: str, params: tuple[Parameter, ...],
                  vocabulary: Vocabulary) -> tuple[FailureMode, ...]:
    """`- name: x` / `effects: [...]` / `probability: p`, or just `- x` (no effects)."""
    failures: list[FailureMode] = []
    for item in f.list_or_empty(node, f"the failures of {what}"):
        if item.kind == SCALAR:
            failures.append(FailureMode(f.name(item, f"failure of {what}"), where=item.where))
            continue
        f.expect_mapping(item, f"a failure of {what}")
        f.check_keys(item, FAILURE_KEYS, ("name",), f"a failure of {what}")
        name = f.name(item.at("name"), f"failure of {what}")
        failure_what = f"failure '{name}' of {what}"
        effects = read_effects(item.get("effects"), f"the effects of {failure_what}", params,
                               vocabulary, item.where)
        probability = None if item.get("probability") is None else \
            f.number(item.at("probability"), f"the probability of {failure_what}", 0.0, 1.0)
        failures.append(FailureMode(name, effects, probability, where=item.where))
    _check_unique_names(failures, f"failure of {what}")
    return tuple(failures)


def read_lifted(node: YNode | None, what: str, params: tuple[Parameter, ...],
                vocabulary: Vocabulary, allow_equality: bool,
                allow_any: bool = False) -> tuple[Literal, ...]:
    literals = unique(parse_literals(node, what))
    for literal in literals:
        vocabulary.check_literal(literal, params, what, allow_equality, allow_any)
    return literals


def read_effects(node: YNode | None, what: str, params: tuple[Parameter, ...],
                 vocabulary: Vocabulary, owner: Where) -> tuple[Literal, ...]:
    """Effects; adding and deleting the same atom is an error at the owner's line. A delete
    may have `_` arguments: `not near(r, _)` deletes near(r, y) for every object y of the
    parameter's type (an add of the same skill wins over it, as in PDDL)."""
    effects = read_lifted(node, what, params, vocabulary, allow_equality=False,
                          allow_any=True)
    added = {lit.atom for lit in effects if lit.positive}
    for literal in effects:
        if not literal.positive and literal.atom in added:
            raise InputError(f"{what} both add and delete '{literal.atom}'",
                             owner.file, owner.line)
    return effects


def read_disturbances(node: YNode | None, vocabulary: Vocabulary) -> tuple[Disturbance, ...]:
    disturbances = []
    for item, name, where in _named_items(node, "disturbances"):
        what = f"disturbance '{name}'"
        f.check_keys(item, DISTURBANCE_KEYS, ("name", "effects"), what)
        params = f.parameters(item.get("parameters"), what, vocabulary.check_type)
        pre = read_lifted(item.get("preconditions"), f"the preconditions of {what}", params,
                          vocabulary, allow_equality=True)
        effects = read_effects(item.get("effects"), f"the effects of {what}", params,
                               vocabulary, where)
        probability = None if item.get("probability") is None else \
            f.number(item.get("probability"), f"the probability of {what}", 0.0, 1.0)
        disturbances.append(Disturbance(name, params, pre, effects, probability, where=where))
    _check_unique_names(disturbances, "disturbance")
    return tuple(disturbances)


def read_contingencies(node: YNode | None, vocabulary: Vocabulary) -> tuple[Contingency, ...]:
    contingencies = []
    for item, name, where in _named_items(node, "contingencies"):
        what = f"contingency '{name}'"
        f.check_keys(item, CONTINGENCY_KEYS, CONTINGENCY_KEYS, what)
        when = read_ground_literals(item.get("when"), f"'when' of {what}", vocabulary, True)
        achieve = read_ground_literals(item.get("achieve"), f"'achieve' of {what}",
                                       vocabulary, True)
        contingencies.append(Contingency(name, when, achieve, where=where))
    _check_unique_names(contingencies, "contingency")
    return tuple(contingencies)


def _named_items(node: YNode | None, what: str):
    """(item, name, where) of a list of mappings that each carry a `name:`."""
    for item in f.list_or_empty(node, what):
        f.expect_mapping(item, f"an entry of {what}")
        if item.get("name") is None:
            raise f.fail(item, f"missing required key 'name' in an entry of {what}")
        yield item, f.name(item.at("name"), f"entry of {what}"), item.where


def _check_unique_names(items, what: str) -> None:
    first: dict[str, int] = {}
    for item in items:
        if item.name in first:
            raise InputError(f"{what} '{item.name}' declared twice (first at line"
                             f" {first[item.name]})", item.where.file, item.where.line)
        first[item.name] = item.where.line


def read_verify(node: YNode | None) -> Regime | None:
    if node is None or node.is_null:
        return None
    return Regime(**read_verify_settings(node))


def read_verify_settings(node: YNode) -> dict[str, str]:
    """The settings a `verify:` block gives, as Regime fields (`from:` sets `start`), in
    field order; the fields it leaves out are not there."""
    f.expect_mapping(node, "verify")
    f.check_keys(node, VERIFY_KEYS, (), "verify")
    given = {VERIFY_FIELDS[key]: (key, value) for key, _, value in node.entries}
    return {field: f.choice(given[field][1], f"verify: {given[field][0]}", values(vocabulary))
            for field, vocabulary in _VERIFY_VALUES.items() if field in given}
