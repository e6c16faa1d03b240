"""`btsynth compare`."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("compare", help="(being written)")
    p.set_defaults(run=run)


def run(args) -> int:
    raise NotImplementedError("compare is being written")
