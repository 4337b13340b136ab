"""The problem file: ``(define (problem NAME) ...)`` over a :class:`Domain` -> Task.

Sections after the header may come in any order, each at most once;
``(:domain NAME)``, ``:init`` and ``:goal`` are required. The objects of the
task are the domain's constants followed by the problem's objects (a name in
both is a duplicate, as in Fast Downward). Every init atom and goal literal is
checked against its predicate's signature, including the types of its objects.

``:init`` holds atoms, ``(not atom)`` (closed world: only checked) and
``(= (f o1 ... on) N)`` function values with N a non-negative integer; the
value of ``total-cost`` is the metric's start and not kept; a derived predicate
may not appear there. The goal is a condition (:mod:`vbp_asp.pddl.formulas`):
its literals are the task's ``goal``, its other conjuncts ``goal_conditions``
(no equality at its top); the only metric is ``(:metric minimize (total-cost))``.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping

from vbp_asp.errors import SourcePos
from vbp_asp.pddl.adl import derived_positions
from vbp_asp.pddl.domain import Domain, parse_root, read_objects
from vbp_asp.pddl.formulas import Scope, parse_condition, parse_natural
from vbp_asp.pddl.sexpr import Cursor, SList, Source, Word, describe
from vbp_asp.pddl.symbols import Requirements, Signature, parse_requirements
from vbp_asp.task.model import Atom, Task

logger = logging.getLogger(__name__)

_SECTIONS = (":domain", ":requirements", ":objects", ":init", ":goal", ":metric")
_UNSUPPORTED_SECTIONS = (":constraints", ":length")


def _sections(cur: Cursor) -> dict[str, SList]:
    src = cur.src
    sections: dict[str, SList] = {}
    expected = "a problem section like '(:init ...)'"
    while not cur.done():
        lst = cur.sublist(expected)
        key = Cursor(src, lst).word(expected)
        if key.text in _UNSUPPORTED_SECTIONS:
            raise src.unsupported(key, key.text)
        if key.text not in _SECTIONS:
            raise src.syntax(key, f"expected a problem section (one of "
                                  f"{', '.join(_SECTIONS)}), got '{key.text}'")
        if key.text in sections:
            raise src.semantic(key, f"duplicate '{key.text}' section")
        sections[key.text] = lst
    for required in (":domain", ":init", ":goal"):
        if required not in sections:
            raise src.syntax(cur.lst.end, f"expected a '({required} ...)' section, got ')'")
    return sections


def parse_problem(text: str, domain: Domain, path: str = "problem.pddl") -> Task:
    """Parse a problem file's text against ``domain`` into a :class:`Task`."""
    src = Source(path)
    cur, name = parse_root(text, src, "problem")
    sections = _sections(cur)
    _check_domain_name(src, sections[":domain"], domain)
    reqs = Requirements(set(domain.requirements | domain.undeclared))
    if ":requirements" in sections:
        reqs.declared |= parse_requirements(Cursor(src, sections[":requirements"], 1))
    table = domain.type_table()
    objects = dict(domain.constants)
    positions = dict(domain.constant_pos)
    if ":objects" in sections:
        read_objects(src, sections[":objects"], table, reqs, objects, positions)
    sig = Signature(domain.predicates, domain.functions, table, objects)
    scope = Scope(src, sig, {}, reqs)
    init, values = _parse_init(scope, sections[":init"], derived_positions(domain.derived))
    goal_cur = Cursor(src, sections[":goal"], 1)
    goal_node = goal_cur.sublist("a goal formula '(...)'")
    goal_cur.end()
    goal, _, goal_conditions = parse_condition(scope, goal_node, goal=True)
    metric = ":metric" in sections and _parse_metric(scope, sections[":metric"])
    reqs.warn_undeclared()
    return Task(
        domain_name=domain.name,
        problem_name=name.text,
        types=domain.types,
        objects=objects,
        predicates=domain.predicates,
        functions=domain.functions,
        actions=domain.actions,
        init=frozenset(init),
        function_values=values,
        goal=tuple(dict.fromkeys(goal)),
        metric=metric,
        constants=frozenset(domain.constants),
        domain_path=domain.path,
        problem_path=path,
        goal_conditions=tuple(dict.fromkeys(goal_conditions)),
        derived=domain.derived,
    )


def _check_domain_name(src: Source, lst: SList, domain: Domain) -> None:
    cur = Cursor(src, lst, 1)
    word = cur.word("a domain name")
    cur.end()
    if word.text != domain.name:
        raise src.semantic(word, f"problem is for domain '{word.text}', "
                                 f"but the domain file defines '{domain.name}'")


def _parse_init(scope: Scope, lst: SList, derived: Mapping[str, SourcePos]
                ) -> tuple[set[Atom], dict[Atom, int]]:
    src = scope.src
    atoms: dict[Atom, bool] = {}
    values: dict[Atom, int] = {}
    value_pos: dict[Atom, SourcePos] = {}
    for item in Cursor(src, lst, 1).rest():
        if not isinstance(item, SList) or not item.items:
            found = describe(item) if isinstance(item, Word) else "'()'"
            raise src.syntax(item, f"expected an atom '(p ...)' or '(= (f ...) N)', got {found}")
        head = item.items[0]
        if not isinstance(head, Word):
            raise src.syntax(head, "expected a predicate name, got '('")
        if head.text == "=":
            _init_value(scope, item, head, values, value_pos)
            continue
        positive = True
        fact, fact_head = item, head
        if head.text == "not":
            cur = Cursor(src, item, 1)
            fact = cur.sublist("an atom after 'not'")
            cur.end()
            fact_head = Cursor(src, fact).word("a predicate name")
            positive = False
        predicate = scope.sig.predicates.get(fact_head.text)
        if predicate is None:
            if fact_head.text == "at" and positive:
                raise src.unsupported(fact_head, "timed initial literals")
            raise scope.unknown_predicate(fact_head)
        if fact_head.text in derived:
            raise src.semantic(fact_head, f"predicate '{fact_head.text}' is derived (:derived "
                                          f"at {derived[fact_head.text]}), so it may not "
                                          "appear in ':init'")
        atom = scope.atom(fact, predicate)
        if atoms.get(atom, positive) != positive:
            raise src.semantic(fact_head, f"{atom} is both true and false in ':init'")
        atoms[atom] = positive
    return {a for a, positive in atoms.items() if positive}, values


def _init_value(scope: Scope, item: SList, head: Word, values: dict[Atom, int],
                value_pos: dict[Atom, SourcePos]) -> None:
    """``(= (f o1 ... on) N)``; ``total-cost``'s start value is checked, not kept."""
    src = scope.src
    cur = Cursor(src, item, 1)
    term = cur.sublist("a function term '(f ...)' after '='")
    number = cur.word("a number")
    cur.end()
    fname = Cursor(src, term).word("a function name")
    value = parse_natural(src, number, "a function value")
    if fname.text == "total-cost" and not term.items[1:]:
        scope.need(":action-costs", fname)
        return
    atom = scope.function_term(term)
    scope.need(":action-costs", head)
    if atom in values and values[atom] != value:
        raise src.semantic(fname, f"conflicting values for {atom}: {values[atom]} "
                                  f"(set at {value_pos[atom]}) and {value}")
    if atom in values:
        logger.warning("%s: warning: %s is set twice in ':init'", src.pos(fname), atom)
    values[atom] = value
    value_pos[atom] = src.pos(fname)


def _parse_metric(scope: Scope, lst: SList) -> bool:
    src = scope.src
    cur = Cursor(src, lst, 1)
    direction = cur.word("'minimize'")
    if direction.text == "maximize":
        raise src.unsupported(direction, "maximize")
    if direction.text != "minimize":
        raise src.syntax(direction, f"expected 'minimize', got '{direction.text}'")
    expr = cur.take("'(total-cost)'")
    cur.end()
    if not (isinstance(expr, SList) and len(expr.items) == 1 and expr.head() == "total-cost"):
        raise src.unsupported(expr, "metric other than (total-cost)")
    scope.need(":action-costs", direction)
    return True
