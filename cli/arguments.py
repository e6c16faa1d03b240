"""Argument types shared by the commands: a bad value is argparse's usage error (exit 2)."""

from __future__ import annotations

import argparse
import re
import sys

from btsynth.errors import InputError
from btsynth.task.regime import DISTURBANCES, FAILURES, STARTS

TYPE_CHECKING = False  # `typing` is not imported for annotations: --help is faster
if TYPE_CHECKING:
    from collections.abc import Collection
    from typing import TextIO

# The library names settings and limits in its own words, in backticks (`max_rounds`); these
# are the options that set them. Every limit a message can name is settable on the command
# that meets it under this option.
OPTIONS = {
    "method": "--method", "planner": "--planner", "shape": "--shape",
    "complete": "--complete", "robust": "--robust", "from": "--from", "engine": "--engine",
    "timeout": "--timeout", "max_nodes": "--max-nodes", "max_search_nodes": "--max-search-nodes",
    "max_rounds": "--max-rounds", "max_configurations": "--max-configurations",
    "max_ticks": "--max-ticks", "runs": "--runs", "max_states": "--max-states",
    "failure_probability": "--failure-probability",
    "disturbance_probability": "--disturbance-probability",
}


def with_options(message: str, command: str | None = None,
                 options: Collection[str] | None = None) -> str:
    """A library message with each `setting` it names written as the option that sets it.

    With the `options` of the `command` that met the message, a setting that command has
    no option for is named as a limit it cannot set (a library limit met inside `compare`
    or `check`), never as an option it lacks."""
    def option(match: re.Match) -> str:
        flag = OPTIONS.get(match[1])
        if flag is None:
            return match[0]
        if options is not None and flag not in options:
            return f"the {match[1].replace('_', ' ')} limit (not an option of `{command}`)"
        return flag
    return re.sub(r"`([a-z_]+)`", option, message)


def text_stream(**outputs: str | None) -> TextIO:
    """Where a command prints its human-readable text: standard error when one of its
    outputs (option name -> path) is `-`, standard output, so that standard output holds
    that output alone (`verify --json - | jq`); standard output otherwise. Two outputs to
    `-` would mix on it: an InputError."""
    from btsynth.io import STDIO

    to_stdout = [name for name, path in outputs.items() if path == STDIO]
    if len(to_stdout) > 1:
        raise InputError(f"{' and '.join(to_stdout)} both write to standard output (-); "
                         f"send all but one to a file")
    return sys.stderr if to_stdout else sys.stdout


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
    parser.add_argument("--from", dest="start", choices=STARTS, default=None,
                        help=f"{start} (default: the domain's verify: block, else init)")
    parser.add_argument("--failures", choices=FAILURES, default=None,
                        help="skill outcomes: none (skills always succeed), declared (the "
                             "spec's failures), any (also 'failed, no effect' for every "
                             "skill) (default: the domain's verify: block, else declared)")
    parser.add_argument("--disturbances", choices=DISTURBANCES, default=None,
                        help="whether the spec's disturbances may fire between ticks "
                             "(default: the domain's verify: block, else declared)")


def add_task_argument(parser) -> None:
    """`--task N`: the goal of task N of the domain's task list instead of its `goal:`."""
    parser.add_argument("--task", type=positive_int, metavar="N", default=None,
                        help="use the goal of task N (from 1) of the domain's tasks: list "
                             "(default: its goal:)")


def with_task(spec, number: int | None):
    """The spec with the goal of task `number`, or the spec itself when none is asked."""
    if number is None:
        return spec
    from btsynth.domain.tasks import select_task

    return select_task(spec, number)
