"""The boundary between clingo's symbols and the task's terms, in one place.

The compiled program names a ground atom ``(p a b)`` as the fluent
``f("p","a","b")`` and a ground action ``(a x y)`` as ``act("a","x","y")``,
every name a clingo string (:mod:`vbp_asp.asp.compiler`). The functions here
translate in both directions; nothing above ``asp/`` handles a symbol.
"""

from __future__ import annotations

from functools import lru_cache

from clingo import Function, String, Symbol

from vbp_asp.task.model import Atom, GroundAction


#: Distinct atoms whose symbols are kept: a symbol costs ~10 µs to build through
#: clingo's C API, and each view of a goal names the same fluents again (the
#: compiled facts, the ground task read back): 18 600 calls over the kitchen
#: catalog's 45 views (SSS), 4 % of its time in process, of which most repeat.
#: clingo keeps every symbol for the process's life anyway.
_KEPT_SYMBOLS = 1 << 16


@lru_cache(maxsize=_KEPT_SYMBOLS)
def fluent_symbol(atom: Atom) -> Symbol:
    """``(p a b)`` -> ``f("p","a","b")``."""
    return Function("f", [String(atom.predicate), *(String(a) for a in atom.args)])


@lru_cache(maxsize=_KEPT_SYMBOLS)
def fluent_fact(kind: str, atom: Atom) -> Symbol:
    """``kind(f("p","a","b"))``, e.g. ``init(...)``: a fact about one fluent."""
    return Function(kind, [fluent_symbol(atom)])


@lru_cache(maxsize=_KEPT_SYMBOLS)
def type_fact(type_name: str, obj: str) -> Symbol:
    """``type("t","o")``: object ``o`` is of type ``t``."""
    return Function("type", [String(type_name), String(obj)])


def atom_of(fluent: Symbol) -> Atom:
    """``f("p","a","b")`` -> ``(p a b)``."""
    predicate, *args = (argument.string for argument in fluent.arguments)
    return Atom(predicate, tuple(args))


def action_symbol(action: GroundAction) -> Symbol:
    """``(a x y)`` -> ``act("a","x","y")``."""
    return Function("act", [String(action.name), *(String(a) for a in action.args)])


def ground_action(act: Symbol) -> GroundAction:
    """``act("a","x","y")`` -> ``(a x y)``: the term's text split, one call into
    clingo instead of one per argument (a name clingo escapes goes argument by
    argument)."""
    text = str(act)
    if "\\" in text:
        name, *args = (argument.string for argument in act.arguments)
    else:
        name, *args = text[5:-2].split('","')
    return GroundAction(name, tuple(args))
