"""A spec as PDDL text: unified-planning's PDDLWriter over `to_problem(spec)`."""

from __future__ import annotations

import os
import re
import warnings
from pathlib import Path

from unified_planning.io import PDDLWriter

from btsynth.domain.model import Spec
from btsynth.domain.up_bridge import to_problem
from btsynth.errors import InputError, ToolError
from btsynth.io import check_output, write_atomic_all


def pddl_texts(spec: Spec) -> tuple[str, str]:
    """(domain.pddl text, problem.pddl text). PDDL is case-insensitive and has reserved
    words: the writer lower-cases names and renames clashing ones (`goal` -> `goal_`).
    The writer calls the domain `NAME-domain` and the problem `NAME-problem`; the spec's
    own domain and problem names are put back."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        writer = PDDLWriter(to_problem(spec))
        domain_text, problem_text = writer.get_domain(), writer.get_problem()
    domain_text = _with_empty_effects(_sorted_constants(domain_text))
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
    return domain_text, problem_text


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


def export_pddl(spec: Spec, directory: str, inputs: tuple[str, ...] = ()) -> tuple[str, str]:
    """Write DIRECTORY/domain.pddl and DIRECTORY/problem.pddl (atomically); their paths."""
    target = Path(directory)
    if target.exists() and not target.is_dir():
        raise InputError("expected an output directory, found a file", directory)
    domain_text, problem_text = pddl_texts(spec)
    paths = (os.path.join(directory, "domain.pddl"), os.path.join(directory, "problem.pddl"))
    for path in paths:  # refuse before writing anything: no half-written export
        check_output(path, inputs)
    target.mkdir(parents=True, exist_ok=True)
    write_atomic_all(zip(paths, (domain_text, problem_text), strict=True), inputs)
    return paths
