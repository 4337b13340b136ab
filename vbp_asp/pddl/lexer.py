"""PDDL tokens with 1-based ``line:col`` positions.

PDDL is a Lisp-like language: a token is ``(``, ``)`` or a *word* (anything
else between white space and parentheses). A ``?`` always begins a word, so
``(aircraft?a)`` is ``aircraft`` applied to ``?a``, as Fast Downward reads it
(IPC zenotravel has it; no PDDL name contains ``?``). ``;`` starts a comment
that runs to the end of the line. Names are case-insensitive, so words are lower-cased here,
once; every later stage sees lower case only.

The tokenizer keeps the position of every token (Fast Downward's loses line
numbers), so that each later error can point at the offending token. It can
start at an arbitrary ``line``/``col`` so that a formula embedded in another
file (a goal in a YAML catalog) reports positions in that file.
"""

from __future__ import annotations

import re
from typing import NamedTuple

_TOKEN = re.compile(r"[()]|\??[^\s();?]+|\?")


class Token(NamedTuple):
    """One token: ``(``, ``)``, a lower-cased word, or ``""`` at the end of input."""

    text: str
    line: int
    col: int

    @property
    def is_end(self) -> bool:
        """True for the end-of-input marker that closes every token list."""
        return not self.text


def tokenize(text: str, line: int = 1, col: int = 1) -> list[Token]:
    """All tokens of ``text``, then one end marker (``Token("", l, c)``).

    ``line``/``col`` give the position of the first character of ``text``;
    the column offset applies to the first line only (later lines start at
    column 1 of the enclosing file). Tabs count as one column, as in clingo.
    """
    tokens: list[Token] = []
    append = tokens.append
    new = tuple.__new__  # three times faster than Token(...) on big files
    offset = col - 1
    lineno = line
    raw = ""
    for lineno, raw in enumerate(text.lower().split("\n"), start=line):
        code = raw.split(";", 1)[0]
        for match in _TOKEN.finditer(code):
            append(new(Token, (match.group(), lineno, match.start() + 1 + offset)))
        offset = 0
    end_col = len(raw.rstrip("\r")) + 1 + (col - 1 if lineno == line else 0)
    append(Token("", lineno, end_col))
    return tokens
