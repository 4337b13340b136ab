"""Effects (with ADL's conditional and quantified ones) and derived predicates.

Effects: ``(and ...)``, atoms (add), ``(not atom)`` (delete),
``(increase (total-cost) N)`` with ``N`` a non-negative integer or a static
function term such as ``(road-length ?from ?to)``, and, nested in any way,
``(forall (?x - t ...) E)`` and ``(when CONDITION E)``. Every atomic effect is
flattened into (the variables of the enclosing ``forall``\\ s, outer first; the
conjunction of the enclosing ``when``\\ s' conditions, outer first; the atom).
Those with neither stay the action's plain add and delete effects; the others
are grouped into one :class:`~vbp_asp.task.model.ConditionalEffect` per
distinct (variables, condition), in order of first appearance, each with the
action's add-after-delete rule (a delete equal to one of its adds is dropped)
and every atom once. A ``forall`` variable that shadows a variable in scope
(a parameter or an outer ``forall``'s) is renamed apart, ``?x`` -> ``?x@1``
(``@`` is in no PDDL name), so that a flattened effect never has two variables
of one name. Costs inside a ``when`` or ``forall`` and numeric effects other
than the total cost's ``increase`` are unsupported.

Derived predicates: ``(:derived (p ?x - t ...) BODY)``, any number of rules per
predicate (their disjunction). ``p`` must be declared in ``:predicates`` with
the same arity; the body is read like a precondition and kept as one
:class:`~vbp_asp.task.formula.And`. No action may change a derived predicate
(checked at the effect), the problem's ``:init`` may not mention one, and the
rules must be stratified (:func:`check_stratified`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

from vbp_asp.errors import PddlSemanticError, SourcePos
from vbp_asp.pddl.formulas import (
    Scope,
    head_of,
    parameters,
    parse_condition,
    parse_natural,
    plural,
    quantified,
)
from vbp_asp.pddl.sexpr import Cursor, Node, SList, Source, Word, describe
from vbp_asp.pddl.symbols import Requirements, Signature
from vbp_asp.task.formula import And, Eq, Formula, Lit, literals, nnf
from vbp_asp.task.graph import components
from vbp_asp.task.model import (
    Atom,
    ConditionalEffect,
    CostTerm,
    DerivedPredicate,
    Equality,
    Literal,
    TypedName,
)

#: Effect keywords outside the fragment -> the feature name reported.
_UNSUPPORTED_EFFECTS = {
    "or": "or", "exists": "exists", "decrease": "decrease", "assign": "assign",
    "scale-up": "scale-up", "scale-down": "scale-down",
}

#: (forall variables, condition literals, equalities, formulas) of a flattened effect.
_Key = tuple[tuple[TypedName, ...], tuple[Literal, ...], tuple[Equality, ...],
             tuple[Formula, ...]]
_PLAIN: _Key = ((), (), (), ())


@dataclass
class Effects:
    """An action's effects: plain added and deleted atoms, its cost terms, and
    its conditional (or quantified) effects."""

    adds: list[Atom] = field(default_factory=list)
    dels: list[Atom] = field(default_factory=list)
    costs: list[CostTerm] = field(default_factory=list)
    conditional: list[ConditionalEffect] = field(default_factory=list)


class _Context(NamedTuple):
    """What encloses an effect: its scope, the ``forall``/``when`` parts so far and
    the ``when`` or ``forall`` word it is inside, if any."""

    scope: Scope
    key: _Key = _PLAIN
    inside: Word | None = None


def parse_effect(scope: Scope, node: Node, derived: Mapping[str, SourcePos] | None = None
                 ) -> Effects:
    """An action's ``:effect``; ``derived``: the derived predicates (no effect may
    change one) with the position of their first rule."""
    groups: dict[_Key, tuple[list[Atom], list[Atom]]] = {_PLAIN: ([], [])}
    costs: list[CostTerm] = []
    # Depth first, left to right, on an explicit stack: nesting depth is unlimited.
    todo = [(node, _Context(scope))]
    while todo:
        item, context = todo.pop()
        todo.extend(reversed(_effect(item, context, groups, costs, derived or {})))
    adds, dels = groups.pop(_PLAIN)
    conditional = []
    for (variables, lits, eqs, forms), (cond_adds, cond_dels) in groups.items():
        add_set = set(cond_adds)
        conditional.append(ConditionalEffect(
            variables, lits, eqs, forms, tuple(dict.fromkeys(cond_adds)),
            tuple(a for a in dict.fromkeys(cond_dels) if a not in add_set)))
    return Effects(adds, dels, costs, conditional)


def _effect(node: Node, context: _Context, groups: dict[_Key, tuple[list[Atom], list[Atom]]],
            costs: list[CostTerm], derived: Mapping[str, SourcePos]
            ) -> list[tuple[Node, _Context]]:
    """Read one effect node; returns the sub-effects still to read."""
    scope = context.scope
    found = head_of(scope, node, "an effect")
    if found is None:
        return []
    lst, head = found
    name = head.text
    if name == "and":
        return [(item, context) for item in lst.items[1:]]
    if name == "forall":
        return [_forall(context, lst, head)]
    if name == "when":
        return [_when(context, lst, head)]
    if name == "increase":
        if context.inside is not None:
            raise scope.src.unsupported(head, "conditional action costs")
        costs.append(_increase(scope, lst, head))
        return []
    adds, dels = groups.setdefault(context.key, ([], []))
    if name == "not":
        cur = Cursor(scope.src, lst, 1)
        inner = cur.take("an atom after 'not'")
        cur.end()
        found = head_of(scope, inner, "an atom")
        if found is None:
            raise scope.src.syntax(inner, "expected an atom after 'not', got '()'")
        dels.append(_effect_atom(scope, *found, derived))
    else:
        adds.append(_effect_atom(scope, lst, head, derived))
    return []


def _forall(context: _Context, lst: SList, head: Word) -> tuple[Node, _Context]:
    scope = context.scope
    scope.need(":conditional-effects", head)
    variables, body = quantified(scope, lst, head)
    taken = set(scope.renames.values())
    renames: dict[str, str] = {}
    named = []
    for v in variables:
        name = v.name
        if name in scope.variables:  # shadowing: renamed apart
            n = 1
            while f"{v.name}@{n}" in taken:
                n += 1
            name = f"{v.name}@{n}"
            taken.add(name)
            renames[v.name] = name
        named.append(TypedName(name, v.types))
    old_vars, lits, eqs, forms = context.key
    key = (old_vars + tuple(named), lits, eqs, forms)
    return body, _Context(scope.inner(variables, renames), key, head)


def _when(context: _Context, lst: SList, head: Word) -> tuple[Node, _Context]:
    scope = context.scope
    scope.need(":conditional-effects", head)
    cur = Cursor(scope.src, lst, 1)
    condition = cur.take("a condition after 'when'")
    body = cur.take("an effect after the condition of 'when'")
    cur.end()
    new_lits, new_eqs, new_forms = parse_condition(scope, condition)
    variables, lits, eqs, forms = context.key
    key = (variables, tuple(dict.fromkeys((*lits, *new_lits))),
           tuple(dict.fromkeys((*eqs, *new_eqs))), tuple(dict.fromkeys((*forms, *new_forms))))
    return body, _Context(scope, key, head)


def _effect_atom(scope: Scope, lst: SList, head: Word, derived: Mapping[str, SourcePos]
                 ) -> Atom:
    name = head.text
    if name in derived:
        raise scope.src.semantic(head, f"predicate '{name}' is derived (:derived at "
                                       f"{derived[name]}), so no action may change it")
    if name in scope.sig.predicates:
        return scope.atom(lst, scope.sig.predicates[name])
    if name in _UNSUPPORTED_EFFECTS:
        raise scope.src.unsupported(head, _UNSUPPORTED_EFFECTS[name])
    if name in ("and", "not", "increase", "forall", "when"):
        raise scope.src.syntax(head, f"expected an atom, got '{name}'")
    if name == "=":
        raise scope.src.semantic(head, "'=' is not allowed in an effect")
    raise scope.unknown_predicate(head)


def _increase(scope: Scope, lst: SList, head: Word) -> CostTerm:
    """``(increase (total-cost) N)`` -> one cost term."""
    src = scope.src
    cur = Cursor(src, lst, 1)
    target = cur.take("'(total-cost)'")
    fname = target.items[0] if isinstance(target, SList) and target.items else None
    if not isinstance(target, SList) or not isinstance(fname, Word):
        raise src.syntax(target, f"expected '(total-cost)', got {describe(target)}")
    if fname.text != "total-cost":
        if fname.text in scope.sig.functions:
            raise src.unsupported(fname, "numeric fluents")
        raise src.semantic(fname, f"unknown function '{fname.text}'")
    if len(target.items) > 1:
        raise src.semantic(fname, f"function 'total-cost' takes 0 arguments, "
                                  f"got {len(target.items) - 1}")
    value = cur.take("a cost (a non-negative integer or a function term)")
    cur.end()
    scope.need(":action-costs", head)
    if isinstance(value, Word) and value.text[0] in "0123456789+-.":
        return CostTerm(constant=parse_natural(src, value, "an action cost"))
    return CostTerm(function=scope.function_term(value))


# -- derived predicates -----------------------------------------------------------------


def parse_derived(src: Source, lst: SList, sig: Signature, reqs: Requirements
                  ) -> DerivedPredicate:
    """``(:derived (p ?x - t ...) BODY)`` -> one rule (``pos``: its ``:derived``)."""
    cur = Cursor(src, lst)
    keyword = cur.keyword(":derived")
    reqs.need(":derived-predicates", src.pos(keyword))
    head_list = cur.sublist("a derived predicate '(name ?x ...)'")
    body = cur.take("a condition after the derived predicate")
    cur.end()
    head_cur = Cursor(src, head_list)
    name_word = head_cur.word("a predicate name")
    name = name_word.text
    predicate = sig.predicates.get(name)
    if predicate is None:
        raise src.semantic(name_word, f"derived predicate '{name}' is not declared in "
                                      "':predicates'")
    params = parameters(src, head_cur, sig.types, reqs, f"derived predicate '{name}'")
    if len(params) != predicate.arity:
        raise src.semantic(name_word, f"derived predicate '{name}' has "
                                      f"{plural(len(params), 'parameter')}, but ':predicates' "
                                      f"declares it with {predicate.arity}")
    scope = Scope(src, sig, {p.name: p.types for p in params}, reqs)
    lits, eqs, forms = parse_condition(scope, body)
    formula = And((*(Lit(lit) for lit in dict.fromkeys(lits)),
                   *(Eq(eq) for eq in dict.fromkeys(eqs)), *dict.fromkeys(forms)))
    return DerivedPredicate(Atom(name, tuple(p.name for p in params)), params, formula,
                            src.pos(keyword))


def derived_positions(rules: Iterable[DerivedPredicate]) -> dict[str, SourcePos]:
    """Each derived predicate with the position of its first rule."""
    positions: dict[str, SourcePos] = {}
    for rule in rules:
        assert rule.pos is not None
        positions.setdefault(rule.head.predicate, rule.pos)
    return positions


def check_stratified(rules: Sequence[DerivedPredicate]) -> None:
    """Fail at the first rule of ``P`` (in file order) whose body, in negation normal
    form, has a negative literal of a derived ``Q`` in ``P``'s strongly connected
    component of the dependency graph (``P -> Q`` when ``Q`` is in a body of ``P``)."""
    derived = {rule.head.predicate for rule in rules}
    graph: dict[str, set[str]] = {p: set() for p in derived}
    for rule in rules:
        graph[rule.head.predicate].update(
            lit.atom.predicate for lit in literals(rule.body) if lit.atom.predicate in derived)
    component = {node: number for number, members in enumerate(components(graph, graph))
                 for node in members}
    for rule in rules:
        p = rule.head.predicate
        for lit in literals(nnf(rule.body)):
            q = lit.atom.predicate
            if not lit.positive and q in derived and component[q] == component[p]:
                raise PddlSemanticError(f"derived predicate '{p}' depends negatively on "
                                        f"'{q}', which depends on '{p}': the rules are not "
                                        "stratified", rule.pos)
