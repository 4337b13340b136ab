"""Atomic output files: a reader sees the old file or the complete new one.

Plans, JSON results, compiled programs and exported problems are written to a
temporary file in the target's directory and renamed over the target, so an
interrupted run never leaves a half-written file behind.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from vbp_asp.errors import InputFileError, SourcePos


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
