"""What several benchmarks measure: the shipped problems."""

from __future__ import annotations

from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
SCALE_DOMAINS = ("household.yaml",)  # its task list has a benchmark of its own: household.py


def shipped() -> list[tuple[str, tuple[str, ...]]]:
    """(name, domain paths) of every shipped YAML domain and PDDL problem, sorted; the
    benchmark-scale domains (SCALE_DOMAINS) have benchmarks of their own."""
    out: list[tuple[str, tuple[str, ...]]] = [
        (p.stem, (str(p),)) for p in sorted((REPO / "domains").glob("*.yaml"))
        if p.name not in SCALE_DOMAINS]
    for domain in sorted((REPO / "domains" / "pddl").glob("*/domain.pddl")):
        for problem in sorted(domain.parent.glob("*.pddl")):
            if problem.name != "domain.pddl":
                out.append((f"{domain.parent.name}/{problem.stem}", (str(domain), str(problem))))
    return out
