"""Writing output files: atomically, and never over an input."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from btsynth.errors import InputError


def write_atomic(path: str | os.PathLike, data: str | bytes, inputs: tuple[str, ...] = ()) -> None:
    """Write `data` to `path` through a temporary file and a rename.

    An interrupted write leaves the old file intact; an output equal to one of `inputs` is
    refused (nothing a user wrote is overwritten without being asked).
    """
    target = Path(path)
    for source in inputs:
        if Path(source).exists() and target.exists() and os.path.samefile(source, target):
            raise InputError(f"output {target} is also an input; refusing to overwrite it",
                             str(target))
    payload = data.encode("utf-8") if isinstance(data, str) else data
    directory = target.parent if str(target.parent) else Path(".")
    if not directory.is_dir():
        raise InputError(f"cannot write {target}: directory {directory} does not exist",
                         str(target))
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=directory)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(payload)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, target)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def refuse_input_as_output(path: str | os.PathLike, inputs: tuple[str, ...]) -> None:
    """Raise the InputError `write_atomic` would, before any work is spent on the output."""
    target = Path(path)
    for source in inputs:
        if Path(source).exists() and target.exists() and os.path.samefile(source, target):
            raise InputError(f"output {target} is also an input; refusing to overwrite it",
                             str(target))
