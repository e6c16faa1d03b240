"""Writing output files: atomically, and never over an input.

`refuse_input_as_output(path, inputs)` lets a command refuse a bad `-o` before it does any
work; `write_atomic(path, data, inputs)` checks again and writes through a temporary file in
the target's directory and one rename, so a reader sees either the old file or the whole new
one, and an interrupted write (an exception, Ctrl-C, a full disk) leaves the old file as it
was and no temporary file behind.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from btsynth.errors import InputError


def refuse_input_as_output(path: str | os.PathLike, inputs: tuple[str, ...] = ()) -> None:
    """InputError if `path` is (the same file as, or a link to) one of `inputs`."""
    target = Path(path)
    if not target.exists():
        return
    for source in inputs:
        if Path(source).exists() and os.path.samefile(source, target):
            raise InputError(f"output {target} is also an input ({source}); refusing to "
                             f"overwrite it", str(target))


def _resolved(path: str | os.PathLike) -> Path:
    """The file a write to `path` must replace: a symbolic link is followed, so the link
    stays a link to the new content."""
    target = Path(path)
    return Path(os.path.realpath(target)) if target.is_symlink() else target


def _mode_for(target: Path) -> int:
    """The permission bits of the new file: the old file's, else what `open` would give."""
    if target.exists():
        return target.stat().st_mode & 0o7777
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def write_atomic(path: str | os.PathLike, data: str | bytes, inputs: tuple[str, ...] = ()) -> None:
    """Write `data` to `path` through a temporary file and a rename.

    An interrupted write leaves the old file intact; an output equal to one of `inputs` is
    refused (nothing a user wrote is overwritten without being asked).
    """
    write_atomic_all(((path, data),), inputs)


def write_atomic_all(files, inputs: tuple[str, ...] = ()) -> None:
    """Write several `(path, data)` files (an export of two PDDL files, say): every output is
    checked and every temporary file written before the first rename, so a refusal or a
    failed write (a full disk) leaves all the old files as they were."""
    files = tuple(files)
    for path, _ in files:
        refuse_input_as_output(path, inputs)
    written: list[tuple[str, Path, str | os.PathLike]] = []
    try:
        for path, data in files:
            written.append((_write_temporary(path, data), _resolved(path), path))
        for tmp, target, path in written:
            try:
                os.replace(tmp, target)
            except OSError as error:
                raise InputError(f"cannot write the file: {error.strerror or error}",
                                 str(path)) from None
    finally:
        for tmp, _, _ in written:
            if os.path.exists(tmp):
                os.unlink(tmp)


def _write_temporary(path: str | os.PathLike, data: str | bytes) -> str:
    """A complete, synced temporary copy of the new `path`, beside it, with its final mode."""
    target = _resolved(path)
    if target.is_dir():
        raise InputError("expected an output file, found a directory", str(path))
    payload = data.encode("utf-8") if isinstance(data, str) else data
    directory = target.parent if str(target.parent) else Path(".")
    if not directory.is_dir():
        raise InputError(f"cannot write {path}: directory {directory} does not exist",
                         str(path))
    mode = _mode_for(target)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=directory)
    except OSError as error:
        raise InputError(f"cannot write into {directory}: {error.strerror}", str(path)) from None
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(payload)
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(tmp, mode)
    except BaseException as error:
        os.unlink(tmp)
        if isinstance(error, OSError):
            raise InputError(f"cannot write the file: {error.strerror or error}",
                             str(path)) from None
        raise
    return tmp
