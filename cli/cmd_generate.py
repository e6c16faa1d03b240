"""`btsynth generate`."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("generate", help="(being written)")
    p.set_defaults(run=run)


def run(args) -> int:
    raise NotImplementedError("generate is being written")
