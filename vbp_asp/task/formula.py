"""Formulas beyond conjunctions of literals (PDDL's ADL and derived predicates).

A precondition, a goal, the condition of a conditional effect and the body of
a derived predicate may be any first-order formula over finite domains:
:class:`Lit` (an atom or its negation), :class:`Eq` (``=`` between terms),
:class:`And`, :class:`Or`, :class:`Not`, :class:`Imply`, :class:`Forall` and
:class:`Exists` (typed variables). The parser keeps the literals at the top
of a conjunction as plain literals (so a STRIPS task has no formula at all)
and every other conjunct as one of these trees.

Two readers of the trees, with nothing else in common on purpose:

- the validator evaluates them directly (:func:`holds`), quantifiers over
  the objects of their types, so a bug in the normal form cannot hide;
- :mod:`vbp_asp.task.normal_form` turns them into literals and axioms for the
  ASP compiler, starting from the negation normal form (:func:`nnf`).

:func:`relax` is FILTER's rule on formulas: in negation normal form every
literal of a dropped predicate becomes *true*, so the formula can only get
weaker (a relaxation, never a strengthening).
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Iterator, Mapping
from dataclasses import dataclass
from typing import Union

from vbp_asp.task.atoms import Atom, Equality, Literal, TypedName


@dataclass(frozen=True)
class Lit:
    """An atom or a negated atom."""

    literal: Literal


@dataclass(frozen=True)
class Eq:
    """``(= a b)`` or its negation between two terms."""

    equality: Equality


@dataclass(frozen=True)
class And:
    items: tuple[Formula, ...]


@dataclass(frozen=True)
class Or:
    items: tuple[Formula, ...]


@dataclass(frozen=True)
class Not:
    item: Formula


@dataclass(frozen=True)
class Imply:
    left: Formula
    right: Formula


@dataclass(frozen=True)
class Forall:
    variables: tuple[TypedName, ...]
    body: Formula


@dataclass(frozen=True)
class Exists:
    variables: tuple[TypedName, ...]
    body: Formula


Formula = Union[Lit, Eq, And, Or, Not, Imply, Forall, Exists]

TRUE: Formula = And(())
FALSE: Formula = Or(())

#: The objects of an ``either`` list of types (``Task.objects_of``).
ObjectsOf = Callable[[tuple[str, ...]], Collection[str]]


def holds(formula: Formula, state: Collection[Atom], binding: Mapping[str, str],
          objects_of: ObjectsOf) -> bool:
    """The truth of ``formula`` in ``state`` under ``binding`` (variable -> object);
    quantifiers range over ``objects_of(types)``."""
    if isinstance(formula, Lit):
        return formula.literal.substitute(binding).holds(state)
    if isinstance(formula, Eq):
        return formula.equality.holds(binding)
    if isinstance(formula, And):
        return all(holds(f, state, binding, objects_of) for f in formula.items)
    if isinstance(formula, Or):
        return any(holds(f, state, binding, objects_of) for f in formula.items)
    if isinstance(formula, Not):
        return not holds(formula.item, state, binding, objects_of)
    if isinstance(formula, Imply):
        return (not holds(formula.left, state, binding, objects_of)
                or holds(formula.right, state, binding, objects_of))
    quantified = [dict(binding, **b) for b in bindings(formula.variables, objects_of)]
    if isinstance(formula, Forall):
        return all(holds(formula.body, state, b, objects_of) for b in quantified)
    return any(holds(formula.body, state, b, objects_of) for b in quantified)


def bindings(variables: tuple[TypedName, ...], objects_of: ObjectsOf
             ) -> Iterator[dict[str, str]]:
    """Every assignment of objects (of fitting types) to ``variables``."""
    if not variables:
        yield {}
        return
    first, rest = variables[0], variables[1:]
    for obj in objects_of(first.types):
        for tail in bindings(rest, objects_of):
            yield {first.name: obj, **tail}


def nnf(formula: Formula, positive: bool = True) -> Formula:
    """The negation normal form of ``formula`` (of its negation if not ``positive``):
    only :class:`Lit`, :class:`Eq`, :class:`And`, :class:`Or`, :class:`Forall` and
    :class:`Exists`, negation only inside literals and equalities."""
    if isinstance(formula, Lit):
        lit = formula.literal
        return formula if positive else Lit(Literal(lit.atom, not lit.positive))
    if isinstance(formula, Eq):
        eq = formula.equality
        return formula if positive else Eq(Equality(eq.left, eq.right, not eq.positive))
    if isinstance(formula, Not):
        return nnf(formula.item, not positive)
    if isinstance(formula, Imply):
        return nnf(Or((Not(formula.left), formula.right)), positive)
    if isinstance(formula, (And, Or)):
        items = tuple(nnf(f, positive) for f in formula.items)
        return (And if isinstance(formula, And) == positive else Or)(items)
    body = nnf(formula.body, positive)
    return (Forall if isinstance(formula, Forall) == positive else Exists)(formula.variables, body)


def relax(formula: Formula, keep: Callable[[str], bool]) -> Formula:
    """FILTER on a formula: its negation normal form with every literal whose
    predicate ``keep`` rejects replaced by true, then simplified."""
    return simplify(_relax(nnf(formula), keep))


def _relax(formula: Formula, keep: Callable[[str], bool]) -> Formula:
    if isinstance(formula, Lit):
        return formula if keep(formula.literal.atom.predicate) else TRUE
    if isinstance(formula, Eq):
        return formula
    if isinstance(formula, (And, Or)):
        return type(formula)(tuple(_relax(f, keep) for f in formula.items))
    assert isinstance(formula, (Forall, Exists)), formula  # nnf leaves nothing else
    return type(formula)(formula.variables, _relax(formula.body, keep))


def simplify(formula: Formula) -> Formula:
    """Flattened nested ``and``/``or``; true and false absorbed (a quantifier over
    true or false is true or false: the type may be empty only for ``exists``
    over true, which is kept)."""
    if isinstance(formula, (And, Or)):
        unit, zero = (TRUE, FALSE) if isinstance(formula, And) else (FALSE, TRUE)
        items: list[Formula] = []
        for item in (simplify(f) for f in formula.items):
            if item == zero:
                return zero
            if item == unit:
                continue
            items.extend(item.items if type(item) is type(formula) else (item,))
        if len(items) == 1:
            return items[0]
        return type(formula)(tuple(dict.fromkeys(items)))
    if isinstance(formula, (Forall, Exists)):
        body = simplify(formula.body)
        if body == TRUE and isinstance(formula, Forall) or body == FALSE:
            return body
        return type(formula)(formula.variables, body)
    if isinstance(formula, Not):
        return Not(simplify(formula.item))
    if isinstance(formula, Imply):
        return Imply(simplify(formula.left), simplify(formula.right))
    return formula


def children(formula: Formula) -> tuple[Formula, ...]:
    """The direct subformulas of ``formula`` (none for a literal or an equality)."""
    if isinstance(formula, (And, Or)):
        return formula.items
    if isinstance(formula, Not):
        return (formula.item,)
    if isinstance(formula, Imply):
        return (formula.left, formula.right)
    if isinstance(formula, (Forall, Exists)):
        return (formula.body,)
    return ()


def leaves(formula: Formula) -> Iterator[Lit | Eq]:
    """Every literal and equality in ``formula``, left to right."""
    todo = [formula]
    while todo:
        item = todo.pop()
        if isinstance(item, (Lit, Eq)):
            yield item
        else:
            todo.extend(reversed(children(item)))


def literals(formula: Formula) -> Iterator[Literal]:
    """Every literal in ``formula`` (with the sign it is written with)."""
    return (leaf.literal for leaf in leaves(formula) if isinstance(leaf, Lit))


def terms(formula: Formula) -> Iterator[str]:
    """Every term of the atoms and equalities in ``formula``."""
    for leaf in leaves(formula):
        if isinstance(leaf, Lit):
            yield from leaf.literal.atom.args
        else:
            yield from (leaf.equality.left, leaf.equality.right)


def substitute(formula: Formula, binding: Mapping[str, str]) -> Formula:
    """``formula`` with its free variables replaced as ``binding`` says (by objects
    or by other variables); variables a quantifier inside binds are left alone."""
    if not binding:
        return formula
    if isinstance(formula, Lit):
        return Lit(formula.literal.substitute(binding))
    if isinstance(formula, Eq):
        return Eq(formula.equality.substitute(binding))
    if isinstance(formula, (Forall, Exists)):
        bound = {v.name for v in formula.variables}
        inner = {k: v for k, v in binding.items() if k not in bound}
        return type(formula)(formula.variables, substitute(formula.body, inner))
    if isinstance(formula, Not):
        return Not(substitute(formula.item, binding))
    if isinstance(formula, Imply):
        return Imply(substitute(formula.left, binding), substitute(formula.right, binding))
    return type(formula)(tuple(substitute(f, binding) for f in formula.items))


def predicates(formula: Formula) -> frozenset[str]:
    """The predicates ``formula`` mentions."""
    return frozenset(lit.atom.predicate for lit in literals(formula))


def free_variables(formula: Formula) -> frozenset[str]:
    """The variables of ``formula`` not bound by one of its quantifiers."""
    if isinstance(formula, Lit):
        return frozenset(t for t in formula.literal.atom.args if t.startswith("?"))
    if isinstance(formula, Eq):
        eq = formula.equality
        return frozenset(t for t in (eq.left, eq.right) if t.startswith("?"))
    if isinstance(formula, (And, Or)):
        return frozenset().union(*(free_variables(f) for f in formula.items))
    if isinstance(formula, Not):
        return free_variables(formula.item)
    if isinstance(formula, Imply):
        return free_variables(formula.left) | free_variables(formula.right)
    return free_variables(formula.body) - {v.name for v in formula.variables}


def to_pddl(formula: Formula) -> str:
    """``formula`` written in PDDL."""
    if isinstance(formula, Lit):
        return str(formula.literal)
    if isinstance(formula, Eq):
        return str(formula.equality)
    if isinstance(formula, (And, Or)):
        word = "and" if isinstance(formula, And) else "or"
        return "(" + " ".join((word, *(to_pddl(f) for f in formula.items))) + ")"
    if isinstance(formula, Not):
        return f"(not {to_pddl(formula.item)})"
    if isinstance(formula, Imply):
        return f"(imply {to_pddl(formula.left)} {to_pddl(formula.right)})"
    word = "forall" if isinstance(formula, Forall) else "exists"
    return f"({word} ({typed_variables(formula.variables)}) {to_pddl(formula.body)})"


def typed_variables(variables: tuple[TypedName, ...]) -> str:
    """``?x - t ?y - (either a b)`` for a PDDL parameter list."""
    parts = []
    for v in variables:
        types = v.types[0] if len(v.types) == 1 else "(either " + " ".join(v.types) + ")"
        parts.append(f"{v.name} - {types}")
    return " ".join(parts)
