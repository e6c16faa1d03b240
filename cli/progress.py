"""Progress of long work on stderr: a bar on a terminal (rich), a line per item otherwise.

The library reports `btsynth.progress.Step`s through a callback; this module draws them. It
never writes to stdout, so piped output and --json files hold only results.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator
from contextlib import contextmanager

from btsynth.progress import Progress, Step, silent


def _lines(command: str, stream) -> Progress:
    def show(step: Step) -> None:
        if not step.total:
            print(f"{command}: {step.message}", file=stream, flush=True)
        elif step.done < step.total:
            print(f"{command}: [{step.done + 1}/{step.total}] {step.message}", file=stream,
                  flush=True)
    return show


@contextmanager
def progress_display(command: str, quiet: bool = False, stream=None) -> Iterator[Progress]:
    """A progress callback for the duration of the block: nothing when quiet, a rich bar
    when the stream (default stderr) is a terminal, else one line per step."""
    stream = stream if stream is not None else sys.stderr
    if quiet:
        yield silent
        return
    if not stream.isatty():
        yield _lines(command, stream)
        return
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn
    from rich.progress import Progress as Bar

    with Bar(TextColumn(f"{command}"), BarColumn(), MofNCompleteColumn(),
             TimeElapsedColumn(), TextColumn("{task.description}"),
             console=Console(file=stream), transient=True) as bar:
        task = bar.add_task("", total=None)

        def show(step: Step) -> None:
            bar.update(task, completed=step.done, total=step.total or None,
                       description=step.message)

        yield show
