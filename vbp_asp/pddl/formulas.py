"""Preconditions, goals and effects: conjunctions of literals, checked.

The supported fragment (SPEC §2) is parsed here and everything outside it is
rejected at its keyword with :class:`~vbp_asp.errors.UnsupportedFeatureError`:

* conditions (preconditions, goals): ``(and ...)`` (nested ones flattened),
  atoms, ``(not atom)``, and in preconditions ``(= t u)`` / ``(not (= t u))``;
* effects: ``(and ...)``, atoms (add), ``(not atom)`` (delete) and
  ``(increase (total-cost) N)`` with ``N`` a non-negative integer or a static
  function term such as ``(road-length ?from ?to)``.

Every term must be a parameter of the enclosing action or a declared
object/constant of a fitting type; predicates and functions must exist with the
arity used. Positions in errors are those of the offending token.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from vbp_asp.pddl.sexpr import Cursor, Node, SList, Source, Word, describe
from vbp_asp.pddl.symbols import Requirements, Signature, type_str
from vbp_asp.task.model import ROOT_TYPE, Atom, CostTerm, Equality, Literal, Predicate

#: Condition keywords outside the fragment -> the feature name reported.
_UNSUPPORTED_CONDITIONS = {
    "or": "or", "imply": "imply", "forall": "forall", "exists": "exists",
    "when": "when", "preference": "preference",
    "<": "numeric comparison", ">": "numeric comparison",
    "<=": "numeric comparison", ">=": "numeric comparison",
}

#: Effect keywords outside the fragment -> the feature name reported.
_UNSUPPORTED_EFFECTS = {
    "forall": "forall", "when": "when", "or": "or", "exists": "exists",
    "decrease": "decrease", "assign": "assign", "scale-up": "scale-up",
    "scale-down": "scale-down",
}

_ARITHMETIC = {"+", "-", "*", "/"}


def _plural(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


@dataclass(frozen=True)
class Scope:
    """Where a formula is read: its file, what it may name, the variables in scope."""

    src: Source
    sig: Signature
    variables: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    reqs: Requirements | None = None

    def need(self, flag: str, where: Word) -> None:
        if self.reqs is not None:
            self.reqs.need(flag, self.src.pos(where))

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
            return text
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
                                          f"{_plural(signature.arity, 'argument')}, "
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


def _head(scope: Scope, node: Node, what: str) -> tuple[SList, Word] | None:
    """The list and its head word; ``None`` for ``()`` (the empty conjunction)."""
    if not isinstance(node, SList):
        raise scope.src.syntax(node, f"expected {what} '(...)', got '{node.text}'")
    if not node.items:
        return None
    head = node.items[0]
    if not isinstance(head, Word):
        raise scope.src.syntax(head, "expected a predicate name or a keyword, got '('")
    return node, head


def parse_condition(scope: Scope, node: Node, goal: bool = False
                    ) -> tuple[list[Literal], list[Equality]]:
    """A precondition (``goal=False``) or goal as literals and equalities."""
    literals: list[Literal] = []
    equalities: list[Equality] = []
    # Depth first, left to right, on an explicit stack: nesting depth is unlimited.
    todo: list[tuple[Node, bool]] = [(node, True)]
    while todo:
        item, positive = todo.pop()
        todo.extend(reversed(_condition(scope, item, positive, goal, literals, equalities)))
    return literals, equalities


def _condition(scope: Scope, node: Node, positive: bool, goal: bool,
               literals: list[Literal], equalities: list[Equality]) -> list[tuple[Node, bool]]:
    """Read one condition node; returns the sub-conditions still to read."""
    found = _head(scope, node, "a condition")
    if found is None:
        return []
    lst, head = found
    src = scope.src
    name = head.text
    if name == "and":
        if not positive:
            raise src.unsupported(head, "negated and")
        return [(item, positive) for item in lst.items[1:]]
    if name == "not":
        cur = Cursor(src, lst, 1)
        inner = cur.take("a condition after 'not'")
        cur.end()
        return [(inner, not positive)]
    if name == "=":
        if goal:
            raise src.unsupported(head, "equality in goal")
        cur = Cursor(src, lst, 1)
        left, right = cur.take("a term after '='"), cur.take("a second term after '='")
        cur.end()
        if isinstance(left, SList) or isinstance(right, SList):
            raise src.unsupported(head, "numeric comparison")
        scope.need(":equality", head)
        equalities.append(Equality(scope.term(left, "", "=", 1, (ROOT_TYPE,)),
                                   scope.term(right, "", "=", 2, (ROOT_TYPE,)), positive))
    elif name in scope.sig.predicates:
        if not positive:
            scope.need(":negative-preconditions", head)
        literals.append(Literal(scope.atom(lst, scope.sig.predicates[name]), positive))
    elif name in _UNSUPPORTED_CONDITIONS:
        raise src.unsupported(head, _UNSUPPORTED_CONDITIONS[name])
    else:
        raise scope.unknown_predicate(head)
    return []


@dataclass
class Effects:
    """An action's effects: added and deleted atoms, and its cost terms."""

    adds: list[Atom] = field(default_factory=list)
    dels: list[Atom] = field(default_factory=list)
    costs: list[CostTerm] = field(default_factory=list)


def parse_effect(scope: Scope, node: Node) -> Effects:
    """An action's ``:effect`` (nested conjunctions flattened)."""
    effects = Effects()
    todo = [node]  # an explicit stack, as in parse_condition
    while todo:
        todo.extend(reversed(_effect(scope, todo.pop(), effects)))
    return effects


def _effect(scope: Scope, node: Node, out: Effects) -> list[Node]:
    """Read one effect node; returns the sub-effects of a conjunction still to read."""
    found = _head(scope, node, "an effect")
    if found is None:
        return []
    lst, head = found
    name = head.text
    if name == "and":
        return lst.items[1:]
    if name == "not":
        cur = Cursor(scope.src, lst, 1)
        inner = cur.take("an atom after 'not'")
        cur.end()
        found = _head(scope, inner, "an atom")
        if found is None:
            raise scope.src.syntax(inner, "expected an atom after 'not', got '()'")
        out.dels.append(_effect_atom(scope, *found))
    elif name == "increase":
        out.costs.append(_increase(scope, lst, head))
    else:
        out.adds.append(_effect_atom(scope, lst, head))
    return []


def _effect_atom(scope: Scope, lst: SList, head: Word) -> Atom:
    name = head.text
    if name in scope.sig.predicates:
        return scope.atom(lst, scope.sig.predicates[name])
    if name in _UNSUPPORTED_EFFECTS:
        raise scope.src.unsupported(head, _UNSUPPORTED_EFFECTS[name])
    if name in ("and", "not", "increase"):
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
