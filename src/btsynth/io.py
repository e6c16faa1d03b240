"""Reading input files and writing output files: bounded, atomic, never over an input.

Outputs. `check_output(path, inputs)` lets a command refuse a bad output before it does any
work: an output that is one of its inputs (or the same file through a link), a directory, a
socket or block device, a file name longer than the file system allows. `write_atomic(path,
data, inputs)` checks again and writes a regular file through a temporary file in the
target's directory and one rename, so a reader sees either the old file or the whole new
one, and an interrupted write (an exception, a full disk, SIGINT, SIGTERM, SIGHUP) leaves the
old file as it was and no temporary file behind. A character device (`/dev/null`), a FIFO or
`-` (standard output) is written to, never renamed over.

Inputs. `read_input(path)` reads a regular file (or `-`, standard input) of at most
MAX_INPUT_BYTES; a device, a FIFO or a directory is refused without being opened for a
blocking read.
"""

from __future__ import annotations

import contextlib
import errno
import os
import signal
import stat
import sys
from collections.abc import Iterable, Iterator

from btsynth.errors import InputError
from btsynth.limits import MAX_INPUT_BYTES

STDIO = "-"  # an input read from standard input, an output written to standard output
DEFAULT_NAME_MAX = 255  # bytes in one file name, where the file system does not say
# signals that would kill the process between a temporary file and its rename: they wait
# (blocked) until the rename or the clean-up is done, then take effect
HELD_SIGNALS = tuple(getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP")
                     if hasattr(signal, name))

PathLike = str | os.PathLike
# Paths are handled with os.path and temporary files are made here: importing pathlib and
# tempfile (with the modules they import) would cost `generate` about a twentieth of its
# start-up (benchmarks/startup.py).
TEMPORARY_ATTEMPTS = 100  # random temporary file names tried, each new with 48 random bits


# --------------------------------------------------------------------------- inputs

def _kind_of(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISCHR(mode):
        return "a character device"
    if stat.S_ISBLK(mode):
        return "a block device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "a special file"


def read_input(path: PathLike, limit: int = MAX_INPUT_BYTES) -> bytes:
    """The bytes of input file `path` (`-`: standard input), at most `limit` of them.

    A missing file, a directory, a device, a FIFO or a file larger than `limit` is an
    InputError; the file is opened without blocking, so a FIFO nobody writes to cannot hang.
    """
    name = str(path)
    if name == STDIO:
        return _bounded(sys.stdin.buffer, name, limit)
    try:
        fd = os.open(name, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except FileNotFoundError:
        raise InputError("no such file", name) from None
    except OSError as error:
        raise InputError(f"cannot read the file: {error.strerror or error}", name) from None
    mode = os.fstat(fd).st_mode
    if not stat.S_ISREG(mode):  # before fdopen, which refuses a directory with an OSError
        os.close(fd)
        raise InputError(f"expected a regular file, found {_kind_of(mode)}", name)
    with os.fdopen(fd, "rb") as handle:
        try:
            return _bounded(handle, name, limit)
        except OSError as error:
            raise InputError(f"cannot read the file: {error.strerror or error}",
                             name) from None


def _bounded(handle, name: str, limit: int) -> bytes:
    data = handle.read(limit + 1)
    if len(data) > limit:
        raise InputError(f"the file is larger than the input size limit ({limit:,} bytes)",
                         name)
    return data


# --------------------------------------------------------------------------- outputs

def _directory_of(path: str) -> str:
    """The directory a file `path` is in (`.` for a bare name)."""
    return os.path.dirname(path) or "."


def _name_max(directory: str) -> int:
    try:
        return os.pathconf(directory if os.path.isdir(directory) else ".", "PC_NAME_MAX")
    except (OSError, ValueError):
        return DEFAULT_NAME_MAX


def _check_name_lengths(target: str) -> None:
    limit = _name_max(_directory_of(target))
    for part in target.split(os.sep):
        size = len(os.fsencode(part))
        if size > limit:
            raise InputError(f"file name too long: {size} bytes, at most {limit}",
                             target[:80] + ("..." if len(target) > 80 else ""))


def _is_stream(mode: int) -> bool:
    """Written to in place, never renamed over: a character device or a FIFO."""
    return stat.S_ISCHR(mode) or stat.S_ISFIFO(mode)


def refuse_input_as_output(path: PathLike, inputs: Iterable[PathLike] = ()) -> None:
    """InputError if `path` is (the same file as, or a link to) one of `inputs`."""
    target = os.fspath(path)
    if target == STDIO or not os.path.exists(target):
        return
    for source in inputs:
        if str(source) != STDIO and os.path.exists(source) and os.path.samefile(source, target):
            raise InputError(f"output {target} is also an input ({source}); refusing to "
                             f"overwrite it", str(target))


def check_output(path: PathLike, inputs: Iterable[PathLike] = ()) -> None:
    """Every refusal `write_atomic` would make that does not depend on the data: call it
    before the work, so a bad output costs nothing."""
    if str(path) == STDIO:
        return
    target = os.fspath(path)
    _check_name_lengths(target)
    refuse_input_as_output(path, inputs)
    try:
        mode = os.stat(target).st_mode
    except (FileNotFoundError, NotADirectoryError):  # a new file (or a bad directory: the
        return  # writer names it)
    except OSError as error:
        raise InputError(f"cannot write the file: {error.strerror or error}", str(path)) \
            from None
    if stat.S_ISDIR(mode):
        raise InputError("expected an output file, found a directory", str(path))
    if not stat.S_ISREG(mode) and not _is_stream(mode):
        raise InputError(f"expected an output file, found {_kind_of(mode)}", str(path))


def _resolved(path: PathLike) -> str:
    """The file a write to `path` must replace: a symbolic link is followed, so the link
    stays a link to the new content."""
    target = os.fspath(path)
    return os.path.realpath(target) if os.path.islink(target) else target


def _mode_for(target: str) -> int:
    """The permission bits of the new file: the old file's, else what `open` would give."""
    if os.path.exists(target):
        return os.stat(target).st_mode & 0o7777
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def write_atomic(path: PathLike, data: str | bytes, inputs: Iterable[PathLike] = ()) -> None:
    """Write `data` to `path` through a temporary file and a rename (a device, a FIFO or
    `-`: written to directly).

    An interrupted write leaves the old file intact; an output equal to one of `inputs` is
    refused (nothing a user wrote is overwritten without being asked).
    """
    write_atomic_all(((path, data),), inputs)


def _payload(data: str | bytes) -> bytes:
    return data.encode("utf-8") if isinstance(data, str) else data


def write_atomic_all(files, inputs: Iterable[PathLike] = ()) -> None:
    """Write several `(path, data)` files (an export of two PDDL files, say): every output is
    checked and every temporary file written before the first rename, so a refusal or a
    failed write (a full disk) leaves all the old files as they were."""
    files = tuple(files)
    inputs = tuple(inputs)
    for path, _ in files:
        check_output(path, inputs)
    regular = [(path, data) for path, data in files if not _writes_in_place(path)]
    with _signals_held():
        written: list[tuple[str, str, PathLike]] = []
        try:
            for path, data in regular:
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
    for path, data in files:
        if _writes_in_place(path):
            _write_in_place(path, _payload(data))


def _writes_in_place(path: PathLike) -> bool:
    if str(path) == STDIO:
        return True
    try:
        return _is_stream(os.stat(path).st_mode)
    except OSError:
        return False


def _write_in_place(path: PathLike, payload: bytes) -> None:
    """Standard output, a character device or a FIFO: written to, not replaced."""
    if str(path) == STDIO:
        sys.stdout.flush()
        sys.stdout.buffer.write(payload)
        sys.stdout.buffer.flush()
        return
    try:
        with open(path, "wb") as handle:
            handle.write(payload)
    except OSError as error:
        raise InputError(f"cannot write the file: {error.strerror or error}", str(path)) \
            from None


@contextlib.contextmanager
def _signals_held() -> Iterator[None]:
    """SIGINT, SIGTERM and SIGHUP wait while temporary files exist: a signal that arrives
    then takes effect once they are renamed or removed, so none is left behind."""
    if not hasattr(signal, "pthread_sigmask") or not HELD_SIGNALS:
        yield
        return
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, HELD_SIGNALS)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


def _temporary_prefix(name: str) -> str:
    """`.NAME.` for the temporary file, NAME shortened so the temporary name stays short
    enough for the file system when NAME itself is near the limit."""
    encoded = os.fsencode(name)
    if len(encoded) > 100:
        name = os.fsdecode(encoded[:100])  # a cut character round-trips as its bytes
    return f".{name}."


def _create_temporary(directory: str, prefix: str) -> tuple[int, str]:
    """A new file `PREFIX<random>.tmp` in `directory`, open for writing and readable by its
    owner only (as `tempfile.mkstemp` makes it), and its path."""
    flags = (os.O_RDWR | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0)
             | getattr(os, "O_CLOEXEC", 0) | getattr(os, "O_BINARY", 0))
    for _ in range(TEMPORARY_ATTEMPTS):
        tmp = os.path.join(directory, f"{prefix}{os.urandom(6).hex()}.tmp")
        try:
            return os.open(tmp, flags, 0o600), tmp
        except FileExistsError:
            continue
    raise FileExistsError(errno.EEXIST, "every temporary file name tried is taken")


def _write_temporary(path: PathLike, data: str | bytes) -> str:
    """A complete, synced temporary copy of the new `path`, beside it, with its final mode."""
    target = _resolved(path)
    if os.path.isdir(target):
        raise InputError("expected an output file, found a directory", str(path))
    payload = _payload(data)
    directory = _directory_of(target)
    if not os.path.isdir(directory):
        raise InputError(f"cannot write {path}: directory {directory} does not exist",
                         str(path))
    mode = _mode_for(target)
    try:
        fd, tmp = _create_temporary(directory, _temporary_prefix(os.path.basename(target)))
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
