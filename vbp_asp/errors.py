"""One small error hierarchy for everything that can be wrong with the input.

Every error carries an optional source position and renders like clingo's and
gcc's own messages, ``path:line:col: error: message``, so editors can jump to it.
Library code raises these; only the CLI turns them into text and exit codes
(see :mod:`vbp_asp.cli.exitcodes`).
"""

from __future__ import annotations

from typing import NamedTuple

#: The exit code of a command stopped by an input error (``vbp-asp``'s
#: :data:`vbp_asp.cli.exitcodes.INPUT_ERROR`; ``python -m vbp_asp.bench`` too).
INPUT_ERROR_EXIT = 30


class SourcePos(NamedTuple):
    """A 1-based line/column position in a named input file."""

    path: str
    line: int
    col: int

    def __str__(self) -> str:
        return f"{self.path}:{self.line}:{self.col}"


def printable(text: str) -> str:
    """``text`` with each non-printable character written as a Python escape (``\\x1b``)."""
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii")
                   for c in text)


class VbpError(Exception):
    """Base of all input errors; ``render()`` gives the one-line user message."""

    kind = "error"

    def __init__(self, message: str, pos: SourcePos | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.pos = pos

    def render(self) -> str:
        """One line; characters that are not printable (control bytes, line
        separators) are shown escaped, so input text echoed in a message can
        neither break the line nor drive the terminal."""
        prefix = f"{self.pos}: " if self.pos is not None else ""
        return printable(f"{prefix}error: {self.message}")

    def __str__(self) -> str:
        return self.render()


class PddlSyntaxError(VbpError):
    """Malformed PDDL text (unbalanced parentheses, unexpected token...)."""


class PddlSemanticError(VbpError):
    """Well-formed PDDL that names unknown things or breaks arities/types."""


class UnsupportedFeatureError(VbpError):
    """A PDDL feature outside the supported fragment (SPEC §2)."""


class ViewsError(VbpError):
    """A bad views file (SPEC §3)."""


class CatalogError(VbpError):
    """A bad goal catalog (SPEC §7)."""


class OptionError(VbpError):
    """A bad command-line or API option (e.g. a malformed mode string)."""


class InputFileError(VbpError):
    """A file that cannot be read: missing, a directory, not UTF-8, empty."""
