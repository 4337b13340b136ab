"""Files in and out: input read with a positioned error for each way it can fail,
output written atomically so that nothing is ever half-written.

:func:`read_text` gives the UTF-8 text of an input file (PDDL, views, catalog,
plan) or raises :class:`~vbp_asp.errors.InputFileError` at the position the
message is about: ``1:1`` for a missing file, a directory, an unreadable or an
empty file, the line and column of the first bad byte for text that is not UTF-8.

:func:`write_atomic` writes an output file (plan, program, pins, exported
problem) to a temporary file next to it, syncs it and renames it into place, so
the path holds the old file or the whole new one, never a part, even when a
time limit or a signal stops the run; a failed or interrupted write removes its
temporary file.
"""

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
    """Write ``text`` to ``path`` atomically (see the module docstring); InputFileError,
    at ``path:1:1``, if it cannot be written."""
    target = Path(path)
    where = SourcePos(str(target), 1, 1)
    directory = target.parent if str(target.parent) else Path(".")
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=directory)
    except OSError as exc:
        raise InputFileError(f"cannot write '{target}': {exc.strerror}", where) from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, target)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        raise InputFileError(f"cannot write '{target}': {exc.strerror}", where) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
