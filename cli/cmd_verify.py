"""`btsynth verify`."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("verify", help="(being written)")
    p.set_defaults(run=run)


def run(args) -> int:
    raise NotImplementedError("verify is being written")
