"""`btsynth simulate`."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("simulate", help="(being written)")
    p.set_defaults(run=run)


def run(args) -> int:
    raise NotImplementedError("simulate is being written")
