"""Nested lists of words with positions, and the error helpers every parser uses.

The tokens of :mod:`vbp_asp.pddl.lexer` are read into a tree of :class:`SList`
(a parenthesised list, with the positions of its ``(`` and ``)``) and
:class:`Word` nodes. The domain and problem parsers walk that tree with a
:class:`Cursor`, whose failures say what was expected and what was found
(``expected ')', got 'foo'``) at the position of what was found.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import NamedTuple, Protocol

from vbp_asp.errors import (
    PddlSemanticError,
    PddlSyntaxError,
    SourcePos,
    UnsupportedFeatureError,
)
from vbp_asp.pddl.lexer import Token
from vbp_asp.pddl.lexer import Token as Word  # a word node is its (lower-cased) token

__all__ = ["Cursor", "Located", "Node", "SList", "Source", "Word", "describe", "read_expression"]


class Located(Protocol):
    """Anything with a 1-based line and column."""

    @property
    def line(self) -> int: ...

    @property
    def col(self) -> int: ...


class SList:
    """A parenthesised list; ``line``/``col`` is its ``(``, ``end`` its ``)``."""

    __slots__ = ("items", "line", "col", "end")

    def __init__(self, line: int, col: int) -> None:
        self.items: list[Node] = []
        self.line = line
        self.col = col
        self.end: Located = self  # the ")" token once the list is closed

    def head(self) -> str | None:
        """The text of the first item when it is a word (``and``, ``:action``...)."""
        if self.items and isinstance(self.items[0], Word):
            return self.items[0].text
        return None

    def __repr__(self) -> str:
        return f"SList({self.items!r}@{self.line}:{self.col})"


Node = Word | SList


def describe(node: Node | Token) -> str:
    """How a found node is named in ``expected X, got Y`` messages."""
    if isinstance(node, SList):
        return "'('"
    if isinstance(node, Token) and node.is_end:
        return "end of file"
    return f"'{node.text}'"


class Source(NamedTuple):
    """The file being parsed: turns positions into the project's errors."""

    path: str

    def pos(self, where: Located) -> SourcePos:
        return SourcePos(self.path, where.line, where.col)

    def syntax(self, where: Located, message: str) -> PddlSyntaxError:
        return PddlSyntaxError(message, self.pos(where))

    def semantic(self, where: Located, message: str) -> PddlSemanticError:
        return PddlSemanticError(message, self.pos(where))

    def unsupported(self, where: Located, feature: str) -> UnsupportedFeatureError:
        return UnsupportedFeatureError(f"unsupported PDDL feature '{feature}'", self.pos(where))


def read_expression(tokens: list[Token], src: Source, end: str = "end of file") -> SList:
    """The one parenthesised expression that ``tokens`` must consist of.

    ``end`` names the end of input in messages about trailing tokens. An
    unclosed list is reported at its ``(`` (the innermost one still open).
    """
    first = tokens[0]
    if first.text != "(":
        raise src.syntax(first, f"expected '(', got {describe(first)}")
    stack: list[SList] = []
    root: SList | None = None
    for tok in tokens:
        text = tok.text
        if root is not None and text:
            raise src.syntax(tok, f"expected {end}, got '{text}'")
        if text == "(":
            new = SList(tok.line, tok.col)
            if stack:
                stack[-1].items.append(new)
            stack.append(new)
        elif text == ")":
            closed = stack.pop()
            closed.end = tok
            if not stack:
                root = closed
        elif text:
            stack[-1].items.append(tok)
        elif stack:
            raise src.syntax(stack[-1], "expected ')' to close this '(', got end of file")
    assert root is not None
    return root


class Cursor:
    """Walks the items of one list, failing with ``expected X, got Y``."""

    def __init__(self, src: Source, lst: SList, start: int = 0) -> None:
        self.src = src
        self.lst = lst
        self.index = start

    def done(self) -> bool:
        return self.index >= len(self.lst.items)

    def peek(self) -> Node | None:
        return None if self.done() else self.lst.items[self.index]

    def take(self, what: str) -> Node:
        """The next item; at the list's end: ``expected WHAT, got ')'``."""
        if self.done():
            raise self.src.syntax(self.lst.end, f"expected {what}, got ')'")
        node = self.lst.items[self.index]
        self.index += 1
        return node

    def word(self, what: str) -> Word:
        node = self.take(what)
        if not isinstance(node, Word):
            raise self.src.syntax(node, f"expected {what}, got '('")
        return node

    def keyword(self, text: str) -> Word:
        """The next item, which must be the word ``text``."""
        node = self.word(f"'{text}'")
        if node.text != text:
            raise self.src.syntax(node, f"expected '{text}', got '{node.text}'")
        return node

    def sublist(self, what: str) -> SList:
        node = self.take(what)
        if not isinstance(node, SList):
            raise self.src.syntax(node, f"expected {what}, got '{node.text}'")
        return node

    def rest(self) -> Iterator[Node]:
        while not self.done():
            yield self.take("")

    def end(self) -> None:
        """Fail unless every item has been taken."""
        node = self.peek()
        if node is not None:
            raise self.src.syntax(node, f"expected ')', got {describe(node)}")
