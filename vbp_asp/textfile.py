"""Reading input files with one clear, positioned error for each way it can fail."""

from __future__ import annotations

import os

from vbp_asp.errors import InputFileError, SourcePos


def read_text(path: str | os.PathLike[str]) -> str:
    """The UTF-8 text of ``path``; InputFileError if missing, a directory, unreadable,
    not UTF-8 (with the line and column of the first bad byte) or empty."""
    name = os.fspath(path)
    start = SourcePos(name, 1, 1)
    if os.path.isdir(name):
        raise InputFileError(f"'{name}' is a directory, not a file", start)
    try:
        with open(name, "rb") as handle:
            data = handle.read()
    except FileNotFoundError:
        raise InputFileError(f"no such file '{name}'", start) from None
    except OSError as exc:
        raise InputFileError(f"cannot read '{name}': {exc.strerror}", start) from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        before = data[: exc.start]
        line = before.count(b"\n") + 1
        col = exc.start - (before.rfind(b"\n") + 1) + 1
        raise InputFileError(f"invalid UTF-8 byte 0x{data[exc.start]:02x} in '{name}'",
                             SourcePos(name, line, col)) from None
    text = text.removeprefix("\ufeff")  # a byte order mark alone is an empty file too
    if not text.strip():
        raise InputFileError(f"'{name}' is empty", start)
    return text
