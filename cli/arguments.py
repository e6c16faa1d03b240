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
