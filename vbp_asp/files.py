"""Reading input files with one clear, positioned error for each way it can fail."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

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


def write_atomic(path: str | os.PathLike[str], text: str) -> None:
    """Write ``text`` to ``path`` atomically (raises InputFileError on failure)."""
    target = Path(path)
    directory = target.parent if str(target.parent) else Path(".")
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=directory)
    except OSError as exc:
        raise InputFileError(f"cannot write '{target}': {exc.strerror}", SourcePos(str(target), 1, 1)) from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, target)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        raise InputFileError(f"cannot write '{target}': {exc.strerror}", SourcePos(str(target), 1, 1)) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
