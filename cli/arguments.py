"""Argument types shared by the commands: a bad value is argparse's usage error (exit 2)."""

from __future__ import annotations

import argparse


def positive_float(text: str) -> float:
    """Seconds and the like: a number greater than 0."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, found '{text}'") from None
    if not value > 0:
        raise argparse.ArgumentTypeError(f"expected a number greater than 0, found '{text}'")
    return value


def positive_int(text: str) -> int:
    """Counts and limits: a whole number of at least 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, found '{text}'") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number of at least 1, found '{text}'")
    return value


GLOSSARY = ("Words used in the output (R, region of attraction, configuration, livelock, dead "
            "end, false success, fair, regime, recoverable, ...) are explained in "
            "docs/glossary.md; the spec language is described in docs/spec.md.")


def add_regime_options(parser, start: str) -> None:
    """--from, --failures, --disturbances: each defaults to the domain's `verify:` block.
    `start` says what init and all mean for this command."""
    parser.add_argument("--from", dest="start", choices=("init", "all"), default=None,
                        help=f"{start} (default: the domain's verify: block, else init)")
    parser.add_argument("--failures", choices=("none", "declared", "any"), default=None,
                        help="skill outcomes: none (skills always succeed), declared (the "
                             "spec's failures), any (also 'failed, no effect' for every "
                             "skill) (default: the domain's verify: block, else declared)")
    parser.add_argument("--disturbances", choices=("none", "declared"), default=None,
                        help="whether the spec's disturbances may fire between ticks "
                             "(default: the domain's verify: block, else declared)")
