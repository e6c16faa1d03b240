"""`btsynth check`."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("check", help="(being written)")
    p.set_defaults(run=run)


def run(args) -> int:
    raise NotImplementedError("check is being written")
