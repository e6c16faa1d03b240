"""`btsynth export-pddl`."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("export-pddl", help="(being written)")
    p.set_defaults(run=run)


def run(args) -> int:
    raise NotImplementedError("export-pddl is being written")
