"""What a PDDL file declares and may use: names, types, signatures, requirements.

* :func:`check_name` enforces the PDDL name syntax (a letter, then letters,
  digits, ``-`` and ``_``; variables start with ``?``).
* :func:`typed_list` reads ``a b - t c - (either t u)`` lists, keeping the words
  so that unknown types can be reported where they are written.
* :class:`TypeTable` answers "is an object declared with these types one of
  those types?" over the (acyclic) type hierarchy.
* :class:`Signature` bundles what formulas are checked against.
* :class:`Requirements` records the first use of each requirement and logs a
  warning for those not declared in ``:requirements`` (as Fast Downward does, it
  never rejects a file for that).
"""

from __future__ import annotations

import difflib
import logging
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import NamedTuple

from vbp_asp.errors import PddlSemanticError, SourcePos
from vbp_asp.pddl.sexpr import Cursor, Source, Word
from vbp_asp.task.model import ROOT_TYPE, Predicate

logger = logging.getLogger(__name__)

_NAME = re.compile(r"[a-z][a-z0-9_\-]*\Z")
_VARIABLE = re.compile(r"\?[a-z][a-z0-9_\-]*\Z")

#: Every requirement flag of PDDL 1.2 to 3.1; an unknown flag is an error (as in
#: Fast Downward's translator).
KNOWN_REQUIREMENTS = frozenset({
    ":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions",
    ":equality", ":existential-preconditions", ":universal-preconditions",
    ":quantified-preconditions", ":conditional-effects", ":fluents", ":numeric-fluents",
    ":object-fluents", ":adl", ":durative-actions", ":duration-inequalities",
    ":continuous-effects", ":derived-predicates", ":timed-initial-literals",
    ":preferences", ":constraints", ":action-costs", ":negation", ":expression-evaluation",
    ":domain-axioms", ":safety-constraints", ":open-world", ":true-negation", ":ucpop",
    ":foreach-expansions", ":dag-expansions", ":subgoals-through-axioms",
    ":action-expansions",
})

#: Flags that include others (PDDL 1.2 ``:adl``; negation came with disjunction).
_IMPLIED = {
    ":adl": {":strips", ":typing", ":equality", ":negative-preconditions",
             ":disjunctive-preconditions", ":existential-preconditions",
             ":universal-preconditions", ":quantified-preconditions", ":conditional-effects"},
    ":disjunctive-preconditions": {":negative-preconditions"},
    ":negation": {":negative-preconditions"},
    ":fluents": {":action-costs"},
    ":numeric-fluents": {":action-costs"},
}


def check_name(src: Source, word: Word, what: str, variable: bool = False) -> str:
    """The word's text if it is a valid name (or ``?variable``), else a syntax error."""
    pattern = _VARIABLE if variable else _NAME
    if not pattern.match(word.text):
        raise src.syntax(word, f"expected {what}, got '{word.text}'")
    return word.text


def duplicate(kind: str, name: str, pos: SourcePos, first: SourcePos) -> PddlSemanticError:
    """``duplicate KIND 'NAME' (first declared at path:line:col)`` at ``pos``."""
    return PddlSemanticError(f"duplicate {kind} '{name}' (first declared at {first})", pos)


def type_str(types: tuple[str, ...]) -> str:
    """``t`` for one type, ``(either t u)`` for several."""
    return types[0] if len(types) == 1 else "(either " + " ".join(types) + ")"


class TypedWord(NamedTuple):
    """A declared name and the words of its types (empty: untyped, i.e. ``object``)."""

    word: Word
    types: tuple[Word, ...]


def typed_list(cur: Cursor, what: str, *, variables: bool, either: bool = True) -> list[TypedWord]:
    """The rest of ``cur`` read as a typed list of names (or of ``?variables``)."""
    src = cur.src
    result: list[TypedWord] = []
    pending: list[Word] = []
    while not cur.done():
        node = cur.take(what)
        if isinstance(node, Word) and node.text == "-":
            if not pending:
                raise src.syntax(node, f"expected {what} before '-'")
            types = _type_spec(cur, either)
            result.extend(TypedWord(w, types) for w in pending)
            pending = []
        elif isinstance(node, Word):
            check_name(src, node, what, variables)
            pending.append(node)
        else:
            raise src.syntax(node, f"expected {what}, got '('")
    result.extend(TypedWord(w, ()) for w in pending)
    return result


def _type_spec(cur: Cursor, either: bool) -> tuple[Word, ...]:
    node = cur.take("a type after '-'")
    if isinstance(node, Word):
        check_name(cur.src, node, "a type after '-'")
        return (node,)
    if not either:
        raise cur.src.unsupported(node, "either in :types")
    inner = Cursor(cur.src, node)
    inner.keyword("either")
    words = []
    while not inner.done():
        word = inner.word("a type name")
        check_name(cur.src, word, "a type name")
        words.append(word)
    if not words:
        raise cur.src.syntax(node.end, "expected a type name, got ')'")
    return tuple(words)


class TypeTable:
    """The type hierarchy: each type with its direct parents, and their closure."""

    def __init__(self, parents: Mapping[str, tuple[str, ...]]) -> None:
        self.parents = parents
        self._closure = {t: self._ancestors(t) for t in parents}
        self._fits: dict[tuple[tuple[str, ...], tuple[str, ...]], bool] = {}

    def _ancestors(self, type_name: str) -> frozenset[str]:
        seen = {ROOT_TYPE}
        todo = [type_name]
        while todo:
            t = todo.pop()
            if t not in seen:
                seen.add(t)
                todo.extend(self.parents.get(t, ()))
        return frozenset(seen)

    def __contains__(self, type_name: object) -> bool:
        return type_name in self._closure

    def fits(self, declared: tuple[str, ...], required: tuple[str, ...]) -> bool:
        """True if something declared with ``declared`` is of one of ``required``."""
        key = (declared, required)
        known = self._fits.get(key)
        if known is None:
            known = self._fits[key] = any(r in self._closure[d] for d in declared
                                          for r in required)
        return known

    def resolve(self, src: Source, words: tuple[Word, ...],
                reqs: Requirements | None = None) -> tuple[str, ...]:
        """Type names for type words (``(object,)`` if none); unknown types are errors."""
        if not words:
            return (ROOT_TYPE,)
        for word in words:
            if word.text not in self._closure:
                raise src.semantic(word, f"unknown type '{word.text}'")
        if reqs is not None:
            reqs.need(":typing", src.pos(words[0]))
        return tuple(dict.fromkeys(w.text for w in words))


class Signature(NamedTuple):
    """What a formula may mention; ``object_kind`` names objects in messages."""

    predicates: Mapping[str, Predicate]
    functions: Mapping[str, Predicate]
    types: TypeTable
    objects: Mapping[str, tuple[str, ...]]
    object_kind: str = "object"


@dataclass
class Requirements:
    """Declared requirement flags and the first use of each needed one."""

    declared: set[str]
    used: dict[str, SourcePos] = field(default_factory=dict)

    def need(self, flag: str, pos: SourcePos) -> None:
        self.used.setdefault(flag, pos)

    def covered(self) -> set[str]:
        flags = set(self.declared)
        for flag in self.declared:
            flags |= _IMPLIED.get(flag, set())
        if ":quantified-preconditions" in flags:
            flags |= {":existential-preconditions", ":universal-preconditions"}
        return flags

    def warn_undeclared(self) -> frozenset[str]:
        """Log one warning per requirement used but not declared (never an error);
        return those requirements."""
        covered = self.covered()
        missing = [(flag, pos) for flag, pos in self.used.items() if flag not in covered]
        for flag, pos in missing:
            logger.warning("%s: warning: requirement '%s' used but not declared", pos, flag)
        return frozenset(flag for flag, _ in missing)


def parse_requirements(cur: Cursor) -> set[str]:
    """The flags of a ``(:requirements ...)`` list (its keyword already taken)."""
    flags = set()
    while not cur.done():
        word = cur.word("a requirement flag like ':strips'")
        if not word.text.startswith(":"):
            raise cur.src.syntax(word, f"expected a requirement flag like ':strips', "
                                       f"got '{word.text}'")
        if word.text not in KNOWN_REQUIREMENTS:
            close = difflib.get_close_matches(word.text, sorted(KNOWN_REQUIREMENTS), n=1)
            raise cur.src.semantic(word, f"unknown requirement '{word.text}'" + (
                f"; did you mean '{close[0]}'?" if close else ""))
        flags.add(word.text)
    return flags

