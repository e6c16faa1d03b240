"""`btsynth show`."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("show", help="(being written)")
    p.set_defaults(run=run)


def run(args) -> int:
    raise NotImplementedError("show is being written")
