"""`load_domain(paths)`: the one entry point from domain files to a checked Spec.

The readers are looked up in `btsynth.registry.READERS`: the PDDL reader (and
unified-planning with it) is imported only when a PDDL file is read."""

from __future__ import annotations

from collections.abc import Sequence

from btsynth import registry
from btsynth.domain.model import Spec
from btsynth.domain.names import check_unique_node_ids
from btsynth.errors import InputError

YAML_SUFFIXES = (".yaml", ".yml")


def load_domain(paths: Sequence[str]) -> Spec:
    """One YAML file, or a PDDL domain file followed by a PDDL problem file."""
    paths = [str(p) for p in paths]
    if len(paths) == 1:
        if paths[0].lower().endswith(".pddl"):
            raise InputError("a PDDL domain needs its problem file too: give DOMAIN.pddl"
                             " PROBLEM.pddl", paths[0])
        spec = registry.load(registry.READERS, "yaml", "reader")(paths[0])
    elif len(paths) == 2:
        for path in paths:
            if path.lower().endswith(YAML_SUFFIXES):
                raise InputError("expected one YAML file, or a PDDL domain file and a PDDL"
                                 " problem file; found a YAML file among two", path)
        spec = registry.load(registry.READERS, "pddl", "reader")(paths[0], paths[1])
    else:
        raise InputError(f"expected one YAML spec, or a PDDL domain file and a problem file;"
                         f" found {len(paths)} files")
    check_node_ids(spec)
    return spec


def check_node_ids(spec: Spec) -> None:
    """Every predicate and skill has a valid node ID of its own (docs/design.md §7)."""
    owners = [(f"predicate '{p.name}'", p.node_id, p.where) for p in spec.predicates]
    owners += [(f"skill '{s.name}'", s.node_id, s.where) for s in spec.skills]
    check_unique_node_ids(owners)
