"""`btsynth validate`."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("validate", help="(being written)")
    p.set_defaults(run=run)


def run(args) -> int:
    raise NotImplementedError("validate is being written")
