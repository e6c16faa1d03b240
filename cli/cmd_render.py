"""`btsynth render`."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("render", help="(being written)")
    p.set_defaults(run=run)


def run(args) -> int:
    raise NotImplementedError("render is being written")
