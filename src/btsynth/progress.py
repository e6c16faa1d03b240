"""Progress of long work, reported through a callback so that the caller decides how to show it.

The library calls `progress(Step(done, total, message))` before each item of a long job
(`done` items finished out of `total`) and once more with `done == total` at the end; a
search of unknown size reports now and then with `total == 0`. It never prints. The command
line draws a bar on a terminal, a line per item otherwise, always on stderr.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass


@dataclass(frozen=True)
class Step:
    done: int  # items finished so far
    total: int  # items in the job; 0 when not known ahead (a search of unknown size)
    message: str  # what is being done now (or what was done, when done == total)


Progress = Callable[[Step], None]


def silent(step: Step) -> None:
    """A progress callback that shows nothing."""
