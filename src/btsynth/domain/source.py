"""Reading a spec file as text, with every way that can go wrong reported as an InputError."""

from __future__ import annotations

from pathlib import Path

from btsynth.errors import InputError


def read_text(path: str) -> str:
    """The file's text (UTF-8), or an InputError saying why it cannot be read as a spec."""
    file = Path(path)
    if not file.exists():
        raise InputError("no such file", path)
    if file.is_dir():
        raise InputError("expected a file, found a directory", path)
    try:
        data = file.read_bytes()
    except OSError as error:
        raise InputError(f"cannot read the file: {error.strerror}", path) from None
    if b"\x00" in data:
        line = data[:data.index(b"\x00")].count(b"\n") + 1
        raise InputError("expected a text file, found binary data (a NUL byte)", path, line)
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        line = data[:error.start].count(b"\n") + 1
        raise InputError(f"expected UTF-8 text, found the byte 0x{data[error.start]:02x}",
                         path, line) from None
    return text


def line_of(text: str, offset: int) -> int:
    """1-based line number of a character offset in `text`."""
    return text.count("\n", 0, offset) + 1
