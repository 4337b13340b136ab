"""The domain file: ``(define (domain NAME) ...)`` -> :class:`Domain`.

Sections may come in any order (Fast Downward only warns about the order
either); each may appear once, ``:action`` and ``:derived`` any number of
times. They are processed in dependency order: types, constants, predicates,
functions, derived predicates (then their stratification is checked), actions.
Decisions (all as in Fast Downward unless said otherwise):

* without ``:types`` every object and parameter has type ``object``; a type
  used but not declared in ``:types`` is an error at its use (Fast Downward
  would crash or silently leave the parameter without objects). A type named
  only as a parent (``car - vehicle`` without declaring ``vehicle``) is
  declared implicitly under ``object``, as every PDDL planner accepts.
* a type listed as its own parent (``a b - a``, common in typed lists) is
  ignored; a longer cycle in the type hierarchy is an error, and so are
  duplicate predicates, functions, actions (Fast Downward only warns about
  those) and parameters.
* in an action, a delete effect equal to one of its add effects is dropped
  (add-after-delete semantics, exactly what Fast Downward does); repeated
  literals and formulas are kept once; so in each conditional effect.
* actions and predicates live in separate namespaces.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import NamedTuple

from vbp_asp.errors import InputFileError, SourcePos
from vbp_asp.pddl.adl import (
    Effects,
    check_stratified,
    derived_positions,
    parse_derived,
    parse_effect,
)
from vbp_asp.pddl.formulas import Scope, parameters, parse_condition
from vbp_asp.pddl.lexer import tokenize
from vbp_asp.pddl.sexpr import Cursor, SList, Source, Word, read_expression
from vbp_asp.pddl.symbols import (
    Requirements,
    Signature,
    TypeTable,
    check_name,
    duplicate,
    parse_requirements,
    typed_list,
)
from vbp_asp.task.formula import Formula
from vbp_asp.task.model import (
    ROOT_TYPE,
    Action,
    DerivedPredicate,
    Equality,
    Literal,
    Predicate,
    TypedName,
)

_SECTIONS = (":requirements", ":types", ":constants", ":predicates", ":functions")
_UNSUPPORTED_SECTIONS = (":durative-action", ":constraints", ":process",
                         ":event", ":timeless", ":extends", ":axiom")
_ACTION_FIELDS = (":parameters", ":precondition", ":effect")


class Domain(NamedTuple):
    """A parsed domain; ``constant_pos`` keeps where constants were declared (for
    messages), ``undeclared`` the requirements used without being declared (already
    warned about, so the problem does not warn again), ``derived`` the rules of
    the derived predicates in file order."""

    name: str
    path: str
    requirements: frozenset[str]
    types: Mapping[str, tuple[str, ...]]
    constants: Mapping[str, tuple[str, ...]]
    constant_pos: Mapping[str, SourcePos]
    predicates: Mapping[str, Predicate]
    functions: Mapping[str, Predicate]
    actions: tuple[Action, ...]
    undeclared: frozenset[str] = frozenset()
    derived: tuple[DerivedPredicate, ...] = ()

    def type_table(self) -> TypeTable:
        return TypeTable(self.types)


def parse_root(text: str, src: Source, kind: str) -> tuple[Cursor, Word]:
    """Tokens of a whole file read as ``(define (KIND NAME) ...)``.

    Returns a cursor on the sections and the NAME word. A file without any
    text is an :class:`InputFileError`, like an unreadable one.
    """
    if not text.strip():
        raise InputFileError("file is empty", SourcePos(src.path, 1, 1))
    root = read_expression(tokenize(text), src)
    cur = Cursor(src, root)
    cur.keyword("define")
    header = cur.sublist(f"'({kind} NAME)'")
    inner = Cursor(src, header)
    inner.keyword(kind)
    name = inner.word(f"a {kind} name")
    check_name(src, name, f"a {kind} name")
    inner.end()
    return cur, name


def _sections(cur: Cursor) -> tuple[dict[str, SList], list[SList], list[SList]]:
    src = cur.src
    sections: dict[str, SList] = {}
    actions: list[SList] = []
    derived: list[SList] = []
    expected = "a domain section like '(:predicates ...)' or '(:action ...)'"
    while not cur.done():
        lst = cur.sublist(expected)
        key = Cursor(src, lst).word(expected)
        if key.text == ":action":
            actions.append(lst)
        elif key.text == ":derived":
            derived.append(lst)
        elif key.text in _UNSUPPORTED_SECTIONS:
            raise src.unsupported(key, key.text)
        elif key.text in _SECTIONS:
            if key.text in sections:
                raise src.semantic(key, f"duplicate '{key.text}' section")
            sections[key.text] = lst
        else:
            raise src.syntax(key, f"expected a domain section (one of "
                                  f"{', '.join(_SECTIONS)}, :action), got '{key.text}'")
    return sections, actions, derived


def parse_domain(text: str, path: str = "domain.pddl") -> Domain:
    """Parse a domain file's text (``path`` is only used in messages)."""
    src = Source(path)
    cur, name = parse_root(text, src, "domain")
    sections, action_lists, derived_lists = _sections(cur)
    reqs = Requirements({":strips"})
    if ":requirements" in sections:
        reqs.declared = parse_requirements(Cursor(src, sections[":requirements"], 1))
    types = _parse_types(src, sections.get(":types"), reqs)
    table = TypeTable(types)
    constants: dict[str, tuple[str, ...]] = {}
    constant_pos: dict[str, SourcePos] = {}
    if ":constants" in sections:
        read_objects(src, sections[":constants"], table, reqs, constants, constant_pos)
    predicates = _parse_signatures(src, sections.get(":predicates"), table, reqs, "predicate")
    functions = _parse_functions(src, sections.get(":functions"), table, reqs)
    sig = Signature(predicates, functions, table, constants, "constant")
    derived = tuple(parse_derived(src, lst, sig, reqs) for lst in derived_lists)
    check_stratified(derived)
    positions = derived_positions(derived)
    actions: list[Action] = []
    seen: dict[str, SourcePos] = {}
    for lst in action_lists:
        action = _parse_action(src, lst, sig, reqs, positions)
        assert action.pos is not None
        if action.name in seen:
            raise duplicate("action", action.name, action.pos, seen[action.name])
        seen[action.name] = action.pos
        actions.append(action)
    undeclared = reqs.warn_undeclared()
    return Domain(name.text, path, frozenset(reqs.declared), types, constants, constant_pos,
                  predicates, functions, tuple(actions), undeclared, derived)


def _parse_types(src: Source, lst: SList | None, reqs: Requirements
                 ) -> dict[str, tuple[str, ...]]:
    """Type -> direct parents, ``object`` first; cycles (other than ``t - t``) are errors."""
    parents: dict[str, list[str]] = {ROOT_TYPE: []}
    where: dict[str, Word] = {}
    if lst is None:
        return {ROOT_TYPE: ()}
    reqs.need(":typing", src.pos(lst))
    for entry in typed_list(Cursor(src, lst, 1), "a type name", variables=False, either=False):
        name = entry.word.text
        if name == "number":
            raise src.semantic(entry.word, "'number' is a reserved type and cannot be declared")
        declared = [w.text for w in entry.types] or [ROOT_TYPE]
        for w in entry.types:
            where.setdefault(w.text, w)
            parents.setdefault(w.text, [ROOT_TYPE] if w.text != ROOT_TYPE else [])
        where.setdefault(name, entry.word)
        own = parents.setdefault(name, [])
        for parent in declared:
            # "t u - t" makes t its own parent: harmless, as in Fast Downward
            if parent not in own and parent != name:
                own.append(parent)
    for name, own in parents.items():
        if len(own) > 1 and ROOT_TYPE in own:
            own.remove(ROOT_TYPE)  # "t - object" next to "t - u": u is the parent
    _check_acyclic(src, parents, where)
    return {name: tuple(own) for name, own in parents.items()}


def _check_acyclic(src: Source, parents: Mapping[str, list[str]],
                   where: Mapping[str, Word]) -> None:
    """Depth-first search; the first cycle found is reported at its first type."""
    state: dict[str, bool] = {}  # False: on the current path, True: finished
    for start in parents:
        if start in state:
            continue
        path = [start]
        state[start] = False
        stack = [iter(parents[start])]
        while stack:
            child = next(stack[-1], None)
            if child is None:
                stack.pop()
                state[path.pop()] = True
            elif state.get(child) is False:
                cycle = path[path.index(child):] + [child]
                raise src.semantic(where[child], "cyclic type hierarchy: " + " - ".join(cycle))
            elif child not in state:
                state[child] = False
                path.append(child)
                stack.append(iter(parents.get(child, ())))


def read_objects(src: Source, lst: SList, table: TypeTable, reqs: Requirements,
                 objects: dict[str, tuple[str, ...]], positions: dict[str, SourcePos]) -> None:
    """Add the typed list of ``(:constants ...)`` / ``(:objects ...)`` to ``objects``."""
    for entry in typed_list(Cursor(src, lst, 1), "an object name", variables=False):
        name = entry.word.text
        if name in objects:
            raise duplicate("object", name, src.pos(entry.word), positions[name])
        objects[name] = table.resolve(src, entry.types, reqs)
        positions[name] = src.pos(entry.word)


def _parse_signatures(src: Source, lst: SList | None, table: TypeTable, reqs: Requirements,
                      kind: str) -> dict[str, Predicate]:
    result: dict[str, Predicate] = {}
    if lst is None:
        return result
    seen: dict[str, SourcePos] = {}
    for item in Cursor(src, lst, 1).rest():
        _add_signature(src, item, table, reqs, kind, result, seen)
    return result


def _add_signature(src: Source, item: object, table: TypeTable, reqs: Requirements, kind: str,
                   result: dict[str, Predicate], seen: dict[str, SourcePos]) -> Predicate:
    what = f"a {kind} declaration '(name ?x ...)'"
    if not isinstance(item, SList):
        assert isinstance(item, Word)
        raise src.syntax(item, f"expected {what}, got '{item.text}'")
    cur = Cursor(src, item)
    word = cur.word(f"a {kind} name")
    name = check_name(src, word, f"a {kind} name")
    if name in seen:
        raise duplicate(kind, name, src.pos(word), seen[name])
    seen[name] = src.pos(word)
    result[name] = Predicate(name, parameters(src, cur, table, reqs, f"{kind} '{name}'"))
    return result[name]


def _parse_functions(src: Source, lst: SList | None, table: TypeTable, reqs: Requirements
                     ) -> dict[str, Predicate]:
    """``(:functions (f ?x - t) - number ...)``: numeric functions only."""
    result: dict[str, Predicate] = {}
    if lst is None:
        return result
    reqs.need(":action-costs", src.pos(lst))
    seen: dict[str, SourcePos] = {}
    cur = Cursor(src, lst, 1)
    while not cur.done():
        item = cur.take("")
        if isinstance(item, Word) and item.text == "-":
            type_node = cur.take("a type after '-'")
            if isinstance(type_node, SList) or type_node.text != "number":
                raise src.unsupported(type_node, "object fluents")
            continue
        _add_signature(src, item, table, reqs, "function", result, seen)
    return result


def _parse_action(src: Source, lst: SList, sig: Signature, reqs: Requirements,
                  derived: Mapping[str, SourcePos]) -> Action:
    cur = Cursor(src, lst, 1)
    name_word = cur.word("an action name")
    name = check_name(src, name_word, "an action name")
    fields: dict[str, SList] = {}
    expected = "one of " + ", ".join(f"'{f}'" for f in _ACTION_FIELDS)
    while not cur.done():
        key = cur.word(expected)
        if key.text not in _ACTION_FIELDS:
            raise src.syntax(key, f"expected {expected}, got '{key.text}'")
        if key.text in fields:
            raise src.semantic(key, f"duplicate '{key.text}' in action '{name}'")
        fields[key.text] = cur.sublist(f"a list '(...)' after '{key.text}'")
    params: tuple[TypedName, ...] = ()
    if ":parameters" in fields:
        params = parameters(src, Cursor(src, fields[":parameters"]), sig.types, reqs,
                            f"action '{name}'")
    scope = Scope(src, sig, {p.name: p.types for p in params}, reqs)
    literals: list[Literal] = []
    equalities: list[Equality] = []
    formulas: list[Formula] = []
    if ":precondition" in fields:
        literals, equalities, formulas = parse_condition(scope, fields[":precondition"])
    effects = Effects()
    if ":effect" in fields:
        effects = parse_effect(scope, fields[":effect"], derived)
    adds, dels, costs = effects.adds, effects.dels, effects.costs
    add_set = set(adds)
    return Action(
        name=name,
        parameters=params,
        preconditions=tuple(dict.fromkeys(literals)),
        equalities=tuple(dict.fromkeys(equalities)),
        add_effects=tuple(dict.fromkeys(adds)),
        del_effects=tuple(a for a in dict.fromkeys(dels) if a not in add_set),
        cost=tuple(costs),
        pos=src.pos(name_word),
        conditions=tuple(dict.fromkeys(formulas)),
        effects=tuple(effects.conditional),
    )
