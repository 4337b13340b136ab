"""asp.symbols: TODO docstring."""

from __future__ import annotations

from collections.abc import Sequence

import clingo
from clingo import Function, String, Symbol

from vbp_asp.task.model import (
    Atom,
    GroundAction,
)


def fluent_symbol(atom: Atom) -> Symbol:
    """``(p a b)`` -> ``f("p","a","b")``."""
    return Function("f", [String(atom.predicate), *(String(a) for a in atom.args)])


def action_symbol(name: str, args: Sequence[str]) -> Symbol:
    """``(a x y)`` -> ``act("a","x","y")``."""
    return Function("act", [String(name), *(String(a) for a in args)])


def ground_action(act: clingo.Symbol) -> GroundAction:
    name, *args = (a.string for a in act.arguments)
    return GroundAction(name, tuple(args))
