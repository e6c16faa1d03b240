"""Reading a spec file as text, with every way that can go wrong reported as an InputError."""

from __future__ import annotations

from btsynth.errors import InputError
from btsynth.io import read_input


def read_text(path: str) -> str:
    """The file's text (UTF-8), or an InputError saying why it cannot be read as a spec
    (missing, not a regular file, larger than the input size limit, not UTF-8 text)."""
    data = read_input(path)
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
