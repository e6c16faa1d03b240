"""A spec as PDDL text: unified-planning's PDDLWriter over `to_problem(spec)`."""

from __future__ import annotations

import os
import re
import warnings
from dataclasses import dataclass
from pathlib import Path

from unified_planning.exceptions import UPException
from unified_planning.io import PDDLWriter

from btsynth.domain.model import Spec
from btsynth.domain.up_bridge import to_problem, up_type_names
from btsynth.errors import InputError, ToolError
from btsynth.io import check_output, write_atomic_all


@dataclass(frozen=True)
class Rename:
    """A name the PDDL text spells differently from the spec."""

    kind: str  # type | object | predicate | action | parameter | domain | problem
    spec_name: str
    pddl_name: str

    def describe(self) -> str:
        return f"{self.kind} '{self.spec_name}' is written as '{self.pddl_name}'"


@dataclass(frozen=True)
class PddlTexts:
    domain: str
    problem: str
    renames: tuple[Rename, ...]


def pddl_texts(spec: Spec) -> PddlTexts:
    """The domain.pddl and problem.pddl texts, and every name they spell differently.

    PDDL is case-insensitive and has reserved words: the writer lower-cases names and renames
    clashing ones (`goal` -> `goal_`); a spec type `object` beside other root types becomes
    `object_type` (see `up_type_names`). The writer calls the domain `NAME-domain` and the
    problem `NAME-problem`; the spec's own domain and problem names are put back (lower-cased).
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        writer = PDDLWriter(to_problem(spec))
        domain_text, problem_text = writer.get_domain(), writer.get_problem()
    domain_text = _with_empty_effects(_sorted_constants(domain_text))
    if "FORALL_EFFECTS" in writer.problem.kind.features:
        domain_text = _with_requirement(domain_text, ":conditional-effects")
    header = re.search(r"\(domain (\S+)-domain\)", domain_text)
    if header is None:
        raise ToolError("unified-planning wrote a PDDL domain without the expected header")
    written = header.group(1)
    domain_name = spec.domain.lower()
    problem_name = (spec.problem or spec.domain).lower()
    domain_text = domain_text.replace(f"(domain {written}-domain)", f"(domain {domain_name})", 1)
    problem_text = problem_text.replace(f"(problem {written}-problem)",
                                        f"(problem {problem_name})", 1)
    problem_text = problem_text.replace(f"(:domain {written}-domain)",
                                        f"(:domain {domain_name})", 1)
    return PddlTexts(domain_text, problem_text, _renames(spec, writer))


def _renames(spec: Spec, writer: PDDLWriter) -> tuple[Rename, ...]:
    """Every spec name that the written PDDL spells differently, in the spec's order."""
    problem = writer.problem
    by_name = {item.name: item for item in (*problem.user_types, *problem.all_objects,
                                            *problem.fluents, *problem.actions)}
    up_types = up_type_names(spec)

    def written(up_name: str) -> str:
        try:
            return writer.get_pddl_name(by_name[up_name])
        except UPException:  # an item the writer never named keeps its name
            return up_name

    names = [("domain", spec.domain, spec.domain.lower())]
    if spec.problem and spec.problem != spec.domain:
        names.append(("problem", spec.problem, spec.problem.lower()))
    names += [("type", t.name, written(up_types[t.name])) for t in spec.types]
    names += [("object", o.name, written(o.name)) for o in spec.objects]
    names += [("predicate", p.name, written(p.name)) for p in spec.predicates]
    names += [("action", s.name, written(s.name)) for s in spec.skills]
    return tuple(Rename(kind, old, new) for kind, old, new in names if old != new)


def _with_requirement(domain_text: str, requirement: str) -> str:
    """The domain with `requirement` at the end of its `:requirements` (once). PDDL puts a
    `forall` effect under `:conditional-effects`, which the writer only declares for `when`
    effects."""
    found = re.search(r"\(:requirements([^)]*)\)", domain_text)
    if found is None or requirement in found.group(1).split():
        return domain_text
    return domain_text[:found.end(1)] + f" {requirement}" + domain_text[found.end(1):]


def _with_empty_effects(domain_text: str) -> str:
    """An action without effects written with `:effect (and)`: the writer leaves the
    `:effect` out, which PDDL requires (planners refuse the file)."""
    lines = domain_text.split("\n")
    result: list[str] = []
    block: list[str] = []

    def close_block() -> None:
        if block and not any(line.startswith("  :effect") for line in block):
            block[-1] = block[-1][:-1] + "\n  :effect (and))"
        result.extend(block)
        block.clear()

    for line in lines:
        if line.startswith(" (:action "):
            close_block()
            block.append(line)
        elif block and line.startswith("  :"):
            block.append(line)
        else:
            close_block()
            result.append(line)
    close_block()
    return "\n".join(result)


_CONSTANTS_BLOCK = re.compile(r"\(:constants\n(.*?)\n \)\n", re.S)


def _sorted_constants(domain_text: str) -> str:
    """The writer keeps a domain's constants in sets, so their order on each `names - type`
    line follows the string hash (it changes with PYTHONHASHSEED): sort each line's names."""
    def sort_lines(block: re.Match) -> str:
        lines = []
        for line in block.group(1).split("\n"):
            names, dash, type_name = line.strip().rpartition(" - ")
            lines.append(f"   {' '.join(sorted(names.split()))} - {type_name}" if dash else line)
        return "(:constants\n" + "\n".join(lines) + "\n )\n"
    return _CONSTANTS_BLOCK.sub(sort_lines, domain_text, count=1)


def export_pddl(spec: Spec, directory: str,
                inputs: tuple[str, ...] = ()) -> tuple[tuple[str, str], tuple[Rename, ...]]:
    """Write DIRECTORY/domain.pddl and DIRECTORY/problem.pddl (atomically): their paths, and
    the names the PDDL spells differently from the spec."""
    paths = (os.path.join(directory, "domain.pddl"), os.path.join(directory, "problem.pddl"))
    for path in paths:  # refuse before any work and before writing anything
        check_output(path, inputs)
    target = Path(directory)
    if target.exists() and not target.is_dir():
        raise InputError("expected an output directory, found a file", directory)
    texts = pddl_texts(spec)
    target.mkdir(parents=True, exist_ok=True)
    write_atomic_all(zip(paths, (texts.domain, texts.problem), strict=True), inputs)
    return paths, texts.renames
