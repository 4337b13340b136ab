"""The incremental encodings unrolled to one fixed horizon, for plain clingo.

The solver driver grounds ``#program step(t)`` / ``check(t)`` shot by shot, but
plain ``clingo`` (and ``python -m clingo``, which has no incmode loop) grounds
only ``base``. This module rewrites the shipped encodings with clingo's own AST
so that every rule of ``step(t)`` / ``check(t)`` ranges over a variable ``T``
guarded by ``time(T)``, and the goal check applies at the horizon::

    #program step(t).                        holds(F,T) :- holds(F,T-1),
    holds(F,t) :- holds(F,t-1),        =>        not deleted(F,T), time(T).
        not deleted(F,t).
    #program check(t). #external query(t).   query(horizon).

The result is one ``base`` program, with ``#const horizon`` overridable by
``-c horizon=N`` on clingo's command line.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from clingo import SymbolType, ast

_STEP_PARTS = frozenset({"step", "check"})


class _Unroll(ast.Transformer):
    """Replace the program parameter ``t`` by the variable ``T``."""

    def visit_SymbolicTerm(self, node: ast.AST) -> ast.AST:  # noqa: N802 (clingo's naming)
        symbol = node.symbol
        if (symbol.type == SymbolType.Function and symbol.name == "t"
                and not symbol.arguments and symbol.positive):
            return ast.Variable(node.location, "T")
        return node

    def visit_Function(self, node: ast.AST) -> ast.AST:  # noqa: N802
        if node.name == "t" and not node.arguments and not node.external:
            return ast.Variable(node.location, "T")
        return node.update(**self.visit_children(node))


def _time_literal(location: ast.Location) -> ast.AST:
    atom = ast.SymbolicAtom(ast.Function(location, "time", [ast.Variable(location, "T")], 0))
    return ast.Literal(location, ast.Sign.NoSign, atom)


def unroll(texts: Iterable[str]) -> str:
    """One fixed-horizon ``base`` program from incremental encoding texts."""
    out: list[str] = ["#const horizon=1.", "time(1..horizon).", "query(horizon)."]
    unroller = _Unroll()
    part = "base"

    def take(stmt: ast.AST) -> None:
        nonlocal part
        if stmt.ast_type == ast.ASTType.Program:
            part = stmt.name
            return
        if part not in _STEP_PARTS:
            out.append(str(stmt))
            return
        if stmt.ast_type == ast.ASTType.External:
            return  # query(t) becomes the fact query(horizon)
        stmt = unroller(stmt)
        if stmt.ast_type in (ast.ASTType.Rule, ast.ASTType.Minimize):
            stmt = stmt.update(body=[*stmt.body, _time_literal(stmt.location)])
        out.append(str(stmt))

    for text in texts:
        part = "base"
        ast.parse_string(text, take)
    return "\n".join(out) + "\n"


def unroll_files(paths: Iterable[Path]) -> str:
    """:func:`unroll` over encoding files, each introduced by a comment."""
    return unroll(path.read_text(encoding="utf-8") for path in paths)
