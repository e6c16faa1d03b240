"""A YAML spec file -> Spec (docs/design.md §3), including `pddl:` files with YAML on top."""

from __future__ import annotations

import dataclasses

from btsynth import registry
from btsynth.domain import yaml_fields as f
from btsynth.domain.model import Spec
from btsynth.domain.names import check_name
from btsynth.domain.source import read_text
from btsynth.domain.tasks import read_tasks
from btsynth.domain.vocabulary import Vocabulary
from btsynth.domain.yaml_skills import (
    OVERLAY_SKILL_KEYS,
    read_annotations,
    read_contingencies,
    read_disturbances,
    read_skills,
    read_verify,
)
from btsynth.domain.yaml_tree import MAPPING, YNode, parse_yaml
from btsynth.domain.yaml_world import (
    read_ground_literals,
    read_initial,
    read_objects,
    read_predicates,
    read_types,
)
from btsynth.errors import InputError

TOP_KEYS = ("domain", "types", "objects", "predicates", "skills", "initial", "goal",
            "contingencies", "disturbances", "verify", "pddl", "tasks")
REQUIRED_KEYS = ("domain", "predicates", "skills", "initial", "goal")
PDDL_MODE_KEYS = ("pddl", "domain", "predicates", "skills", "contingencies", "disturbances",
                  "verify")


def load_yaml(path: str) -> Spec:
    root = _root(path)
    if "pddl" in root.keys():
        return _load_over_pddl(root, path)
    f.check_keys(root, TOP_KEYS, REQUIRED_KEYS, "the spec")
    domain = f.name(root.at("domain"), "domain")
    types = read_types(root.get("types"), root.get("objects"))
    objects = read_objects(root.get("objects"), types)
    predicates = read_predicates(root.at("predicates"), Vocabulary(types, objects, ()))
    vocabulary = Vocabulary(types, objects, predicates)
    return Spec(
        domain=domain, source=path, types=types, objects=objects, predicates=predicates,
        skills=read_skills(root.at("skills"), vocabulary),
        initial=read_initial(root.at("initial"), vocabulary),
        goal=read_ground_literals(root.get("goal"), "goal", vocabulary, required=True),
        contingencies=read_contingencies(root.get("contingencies"), vocabulary),
        disturbances=read_disturbances(root.get("disturbances"), vocabulary),
        verify=read_verify(root.get("verify")), problem=domain,
        tasks=read_tasks(root.get("tasks"), vocabulary))


def _root(path: str) -> YNode:
    root = parse_yaml(read_text(path), path)
    if root is None:
        raise InputError(f"empty file: expected a mapping with the keys"
                         f" {', '.join(REQUIRED_KEYS)}", path, 1)
    if root.kind != MAPPING and root.raw.lstrip().startswith("<"):
        raise f.fail(root, "expected a YAML spec, found XML (a behavior tree given where the "
                           "domain goes?)")
    return f.expect_mapping(root, "the spec (the top level of the file)")


def _load_over_pddl(root: YNode, path: str) -> Spec:
    """`pddl: {domain: d.pddl, problem: p.pddl}` plus durations, costs, failures, node IDs,
    contingencies and disturbances written over the PDDL names."""
    f.check_keys(root, PDDL_MODE_KEYS, ("pddl",), "a spec with 'pddl:' (types, objects,"
                 " predicates' parameters, initial and goal come from the PDDL files)")
    files = f.expect_mapping(root.at("pddl"), "pddl")
    f.check_keys(files, ("domain", "problem"), ("domain", "problem"), "pddl")
    from pathlib import Path  # here only: the plain YAML path starts without pathlib

    here = Path(path).parent
    load_pddl = registry.load(registry.READERS, "pddl", "reader")
    base = load_pddl(str(here / f.text(files.at("domain"), "pddl: domain")),
                     str(here / f.text(files.at("problem"), "pddl: problem")))
    domain = root.get("domain")
    if domain is not None and f.text(domain, "domain") != base.domain:
        raise f.fail(domain, f"domain '{f.text(domain, 'domain')}'"
                             f" does not match the PDDL domain '{base.domain}'")
    vocabulary = Vocabulary(base.types, base.objects, _predicates_over(root, base))
    return dataclasses.replace(
        base, source=path, predicates=vocabulary.predicates,
        skills=_skills_over(root.get("skills"), base, vocabulary),
        contingencies=read_contingencies(root.get("contingencies"), vocabulary),
        disturbances=read_disturbances(root.get("disturbances"), vocabulary),
        verify=read_verify(root.get("verify")))


def _predicates_over(root: YNode, base: Spec):
    """The PDDL predicates, with the node IDs `predicates: {name: {node_id: Id}}` gives."""
    overrides = {}
    for key, key_node, body in f.mapping_or_empty(root.get("predicates"), "predicates"):
        check_name(key, "predicate", key_node.where)
        if key.lower() not in {p.name for p in base.predicates}:
            raise f.fail(key_node, f"unknown predicate '{key}'; the PDDL domain has:"
                                   f" {', '.join(p.name for p in base.predicates)}")
        f.expect_mapping(body, f"predicate '{key}'")
        f.check_keys(body, ("node_id",), ("node_id",), f"predicate '{key}' (over PDDL)")
        overrides[key.lower()] = f.text(body.at("node_id"), f"the node_id of '{key}'")
    return tuple(dataclasses.replace(p, node_id=overrides.get(p.name, p.node_id))
                 for p in base.predicates)


def _skills_over(node: YNode | None, base: Spec, vocabulary: Vocabulary):
    """The PDDL actions, with durations, costs, failures and node IDs from `skills:`."""
    annotations = {}
    for key, key_node, body in f.mapping_or_empty(node, "skills"):
        name = key.lower()
        if name not in {s.name for s in base.skills}:
            raise f.fail(key_node, f"unknown skill '{key}'; the PDDL domain's actions are:"
                                   f" {', '.join(s.name for s in base.skills)}")
        what = f"skill '{key}'"
        f.expect_mapping(body, what)
        f.check_keys(body, OVERLAY_SKILL_KEYS, (), f"{what} (over PDDL)")
        annotations[name] = read_annotations(body, what, base.skill(name).parameters,
                                             vocabulary)
    return tuple(dataclasses.replace(s, **annotations.get(s.name, {})) for s in base.skills)
