"""Preconditions, goals and the conditions of effects: literals and formula trees, checked.

The fragment (SPEC §2) is parsed here and everything outside it is rejected at
its keyword with :class:`~vbp_asp.errors.UnsupportedFeatureError`. A condition
(precondition, goal, condition of a ``when``, body of a derived predicate) is
read by :func:`parse_condition` as three parts of one conjunction:

* literals: atoms and ``(not atom)`` at the top of the (flattened) ``and``;
* equalities: ``(= t u)`` / ``(not (= t u))`` there (not at the top of a goal);
* formulas: every other top-level conjunct (``or``, ``imply``, ``forall``,
  ``exists``, ``not`` over a non-atom) as one tree of
  :mod:`vbp_asp.task.formula` (``Lit``, ``Eq``, ``And``, ``Or``, ``Not``,
  ``Imply``, ``Forall``, ``Exists``; the negation of a literal is a literal).

So a STRIPS condition has no formula at all. Quantified variables are typed
like parameters and are in scope in their body only (an inner variable
shadows an outer one of the same name). Numeric comparisons, ``preference``
and ``when`` in a condition stay unsupported. Effects and derived predicates
are in :mod:`vbp_asp.pddl.adl`.

Every term must be a variable in scope or a declared object/constant of a
fitting type; predicates and functions must exist with the arity used.
Positions in errors are those of the offending token.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from vbp_asp.pddl.sexpr import Cursor, Node, SList, Source, Word
from vbp_asp.pddl.symbols import Requirements, Signature, TypeTable, type_str, typed_list
from vbp_asp.task.formula import And, Eq, Exists, Forall, Formula, Imply, Lit, Not, Or
from vbp_asp.task.model import ROOT_TYPE, Atom, Equality, Literal, Predicate, TypedName

#: Condition keywords outside the fragment -> the feature name reported (the first
#: four only where literals alone are allowed: ``literals_only``).
_UNSUPPORTED_CONDITIONS = {
    "or": "or", "imply": "imply", "forall": "forall", "exists": "exists",
    "when": "when", "preference": "preference",
    "<": "numeric comparison", ">": "numeric comparison",
    "<=": "numeric comparison", ">=": "numeric comparison",
}

#: Keywords that start a formula tree (as a top-level conjunct or under ``not``).
_TREES = frozenset({"and", "or", "imply", "forall", "exists"})

#: The requirement each formula keyword needs.
_NEEDS = {"or": ":disjunctive-preconditions", "imply": ":disjunctive-preconditions",
          "not": ":disjunctive-preconditions", "forall": ":universal-preconditions",
          "exists": ":existential-preconditions"}

#: Deepest nesting of a formula tree: the model's formula functions recurse.
MAX_DEPTH = 200

_ARITHMETIC = {"+", "-", "*", "/"}


def plural(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


@dataclass(frozen=True)
class Scope:
    """Where a formula is read: its file, what it may name, the variables in scope
    (as written -> types) and ``renames`` (as written -> name in the model, for
    effect variables renamed apart from the ones they shadow)."""

    src: Source
    sig: Signature
    variables: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    reqs: Requirements | None = None
    renames: Mapping[str, str] = field(default_factory=dict)

    def need(self, flag: str, where: Word) -> None:
        if self.reqs is not None:
            self.reqs.need(flag, self.src.pos(where))

    def inner(self, variables: tuple[TypedName, ...], renames: Mapping[str, str] | None = None
              ) -> Scope:
        """This scope with ``variables`` added (shadowing those of the same name);
        ``renames``: the model names of some of them (default: as written)."""
        names = {v.name for v in variables}
        kept = {k: v for k, v in self.renames.items() if k not in names}
        return Scope(self.src, self.sig, {**self.variables, **{v.name: v.types for v in variables}},
                     self.reqs, {**kept, **(renames or {})})

    def term(self, node: Node, owner_kind: str, owner: str, index: int,
             required: tuple[str, ...]) -> str:
        """A checked term: a variable in scope or an object of a required type."""
        src = self.src
        if not isinstance(node, Word):
            raise src.syntax(node, "expected a variable or an object name, got '('")
        text = node.text
        if text.startswith("?"):
            if text not in self.variables:
                raise src.semantic(node, f"unknown variable '{text}'")
            return self.renames.get(text, text)
        declared = self.sig.objects.get(text)
        kind = self.sig.object_kind
        if declared is None:
            raise src.semantic(node, f"unknown {kind} '{text}'")
        if not self.sig.types.fits(declared, required):
            raise src.semantic(node, f"{kind} '{text}' has type '{type_str(declared)}', but "
                                     f"argument {index} of {owner_kind} '{owner}' needs type "
                                     f"'{type_str(required)}'")
        return text

    def atom(self, lst: SList, signature: Predicate, kind: str = "predicate") -> Atom:
        """``(name t1 ... tn)`` checked against ``signature`` (arity, term types)."""
        head = lst.items[0]
        args = lst.items[1:]
        if len(args) != signature.arity:
            raise self.src.semantic(head, f"{kind} '{signature.name}' takes "
                                          f"{plural(signature.arity, 'argument')}, "
                                          f"got {len(args)}")
        params = signature.parameters
        terms = [self.term(args[i], kind, signature.name, i + 1, params[i].types)
                 for i in range(len(args))]
        return Atom(signature.name, tuple(terms))

    def function_term(self, node: Node) -> Atom:
        """A static function term ``(f t1 ... tn)`` (or a bare 0-ary ``f``)."""
        if isinstance(node, Word):
            lst = SList(node.line, node.col)
            lst.items.append(node)
            lst.end = node
        else:
            lst = node
        if not lst.items:
            raise self.src.syntax(lst.end, "expected a function name, got ')'")
        head = lst.items[0]
        if not isinstance(head, Word):
            raise self.src.syntax(head, "expected a function name, got '('")
        if head.text in _ARITHMETIC:
            raise self.src.unsupported(head, "numeric expressions")
        if head.text == "total-cost":
            raise self.src.unsupported(head, "numeric fluents")
        signature = self.sig.functions.get(head.text)
        if signature is None:
            raise self.src.semantic(head, f"unknown function '{head.text}'")
        return self.atom(lst, signature, "function")

    def unknown_predicate(self, head: Word) -> Exception:
        name = head.text
        if name in self.sig.functions:
            return self.src.semantic(head, f"'{name}' is a function, not a predicate")
        return self.src.semantic(head, f"unknown predicate '{name}'")


def parameters(src: Source, cur: Cursor, table: TypeTable, reqs: Requirements | None,
               owner: str, noun: str = "parameter") -> tuple[TypedName, ...]:
    """The rest of ``cur`` as typed variables (``?x ?y - t ?z``; untyped: ``object``);
    a variable twice is an error at the second."""
    params: dict[str, TypedName] = {}
    for entry in typed_list(cur, "a variable like '?x'", variables=True):
        name = entry.word.text
        if name in params:
            raise src.semantic(entry.word, f"duplicate {noun} '{name}' in {owner}")
        params[name] = TypedName(name, table.resolve(src, entry.types, reqs))
    return tuple(params.values())


def quantified(scope: Scope, lst: SList, keyword: Word) -> tuple[tuple[TypedName, ...], Node]:
    """``(KEYWORD (?x - t ...) BODY)`` -> the variables and the body node."""
    src, word = scope.src, keyword.text
    cur = Cursor(src, lst, 1)
    variables = cur.sublist(f"a variable list '(...)' after '{word}'")
    body = cur.take(f"a body after the variables of '{word}'")
    cur.end()
    return parameters(src, Cursor(src, variables), scope.sig.types, scope.reqs,
                      f"'{word}'", "variable"), body


def head_of(scope: Scope, node: Node, what: str) -> tuple[SList, Word] | None:
    """The list and its head word; ``None`` for ``()`` (the empty conjunction)."""
    if not isinstance(node, SList):
        raise scope.src.syntax(node, f"expected {what} '(...)', got '{node.text}'")
    if not node.items:
        return None
    head = node.items[0]
    if not isinstance(head, Word):
        raise scope.src.syntax(head, "expected a predicate name or a keyword, got '('")
    return node, head


def parse_condition(scope: Scope, node: Node, goal: bool = False, *, literals_only: bool = False
                    ) -> tuple[list[Literal], list[Equality], list[Formula]]:
    """A precondition (``goal=False``) or goal as literals, equalities and formulas
    (see the module's description; ``goal``: no equality at the top).
    ``literals_only``: a formula is unsupported, at its keyword."""
    parts: tuple[list[Literal], list[Equality], list[Formula]] = ([], [], [])
    # Depth first, left to right, on an explicit stack: nesting depth is unlimited.
    todo: list[tuple[Node, bool]] = [(node, True)]
    while todo:
        item, positive = todo.pop()
        todo.extend(reversed(_condition(scope, item, positive, goal, literals_only, parts)))
    return parts


def _condition(scope: Scope, node: Node, positive: bool, goal: bool, literals_only: bool,
               parts: tuple[list[Literal], list[Equality], list[Formula]]
               ) -> list[tuple[Node, bool]]:
    """Read one top-level conjunct; returns the sub-conjuncts still to read."""
    found = head_of(scope, node, "a condition")
    if found is None:
        return []
    lst, head = found
    src = scope.src
    name = head.text
    literals, equalities, formulas = parts
    if name == "and":
        if not positive:
            raise src.unsupported(head, "negated and")
        return [(item, positive) for item in lst.items[1:]]
    if name == "not":
        cur = Cursor(src, lst, 1)
        inner = cur.take("a condition after 'not'")
        cur.end()
        if literals_only or not (isinstance(inner, SList) and inner.head() in _TREES):
            return [(inner, not positive)]
        formula = formula_tree(scope, lst)
        formulas.append(formula if positive else negation(scope, head, formula))
    elif name == "=":
        if goal:
            raise src.unsupported(head, "equality in goal")
        equalities.append(_equality(scope, lst, head, positive))
    elif name in scope.sig.predicates:
        if not positive:
            scope.need(":negative-preconditions", head)
        literals.append(Literal(scope.atom(lst, scope.sig.predicates[name]), positive))
    elif name in _TREES and not literals_only:
        assert positive  # a negated tree is read whole, at its 'not'
        formulas.append(formula_tree(scope, lst))
    elif name in _UNSUPPORTED_CONDITIONS:
        raise src.unsupported(head, _UNSUPPORTED_CONDITIONS[name])
    else:
        raise scope.unknown_predicate(head)
    return []


def _equality(scope: Scope, lst: SList, head: Word, positive: bool) -> Equality:
    src = scope.src
    cur = Cursor(src, lst, 1)
    left, right = cur.take("a term after '='"), cur.take("a second term after '='")
    cur.end()
    if isinstance(left, SList) or isinstance(right, SList):
        raise src.unsupported(head, "numeric comparison")
    scope.need(":equality", head)
    return Equality(scope.term(left, "", "=", 1, (ROOT_TYPE,)),
                    scope.term(right, "", "=", 2, (ROOT_TYPE,)), positive)


def negation(scope: Scope, word: Word, formula: Formula) -> Formula:
    """``(not formula)``: a literal or equality with the other sign, the item of a
    negation, else a :class:`Not` (a disjunctive precondition)."""
    if isinstance(formula, Lit):
        lit = formula.literal
        if lit.positive:
            scope.need(":negative-preconditions", word)
        return Lit(Literal(lit.atom, not lit.positive))
    if isinstance(formula, Eq):
        eq = formula.equality
        return Eq(Equality(eq.left, eq.right, not eq.positive))
    if isinstance(formula, Not):
        return formula.item
    scope.need(_NEEDS["not"], word)
    return Not(formula)


def formula_tree(scope: Scope, node: Node, depth: int = 0) -> Formula:
    """``node`` as one formula tree (``()`` is the empty conjunction, true)."""
    found = head_of(scope, node, "a condition")
    if found is None:
        return And(())
    lst, head = found
    src = scope.src
    if depth >= MAX_DEPTH:
        raise src.semantic(head, f"formula nested deeper than {MAX_DEPTH} levels")
    name = head.text
    if name in ("and", "or"):
        if name == "or":
            scope.need(_NEEDS[name], head)
        items = tuple(formula_tree(scope, item, depth + 1) for item in lst.items[1:])
        return And(items) if name == "and" else Or(items)
    if name in ("not", "imply"):
        cur = Cursor(src, lst, 1)
        first = cur.take("a condition after 'not'" if name == "not"
                         else "a condition after 'imply'")
        second = None if name == "not" else cur.take("a second condition after 'imply'")
        cur.end()
        left = formula_tree(scope, first, depth + 1)
        if second is None:
            return negation(scope, head, left)
        scope.need(_NEEDS[name], head)
        return Imply(left, formula_tree(scope, second, depth + 1))
    if name in ("forall", "exists"):
        scope.need(_NEEDS[name], head)
        variables, body = quantified(scope, lst, head)
        inner = formula_tree(scope.inner(variables), body, depth + 1)
        return Forall(variables, inner) if name == "forall" else Exists(variables, inner)
    if name == "=":
        return Eq(_equality(scope, lst, head, True))
    if name in scope.sig.predicates:
        return Lit(Literal(scope.atom(lst, scope.sig.predicates[name])))
    if name in _UNSUPPORTED_CONDITIONS:
        raise src.unsupported(head, _UNSUPPORTED_CONDITIONS[name])
    raise scope.unknown_predicate(head)


#: Largest number accepted: clingo's integers are 32-bit signed.
MAX_NUMBER = 2**31 - 1


def parse_natural(src: Source, word: Word, what: str) -> int:
    """A non-negative integer (Fast Downward rejects negative and fractional numbers)
    of at most MAX_NUMBER."""
    if not (word.text.isascii() and word.text.isdigit()):
        raise src.semantic(word, f"{what} must be a non-negative integer, got '{word.text}'")
    value = int(word.text)
    if value > MAX_NUMBER:
        raise src.semantic(word, f"{what} must be at most {MAX_NUMBER}, got '{word.text}'")
    return value
