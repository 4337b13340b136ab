"""The terms of the task model: atoms, literals, equalities and typed names.

Separate from :mod:`vbp_asp.task.model` so that formulas
(:mod:`vbp_asp.task.formula`) and schemas can both be built from them;
:mod:`vbp_asp.task.model` re-exports every name.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping
from dataclasses import dataclass
from typing import NamedTuple

ROOT_TYPE = "object"


def is_variable(term: str) -> bool:
    """True for an action parameter (``?x``), false for an object name."""
    return term.startswith("?")


@dataclass(frozen=True, order=True)
class Atom:
    """A predicate applied to terms, e.g. ``(inside ?o ?c)`` or ``(hot water)``."""

    predicate: str
    args: tuple[str, ...] = ()

    def substitute(self, binding: Mapping[str, str]) -> Atom:
        """This atom with every variable in ``binding`` replaced by its value."""
        return Atom(self.predicate, tuple([binding.get(a, a) for a in self.args]))

    def __str__(self) -> str:
        return "(" + " ".join((self.predicate, *self.args)) + ")"


@dataclass(frozen=True, order=True)
class Literal:
    """An atom or its negation (in preconditions and goals)."""

    atom: Atom
    positive: bool = True

    def holds(self, state: Collection[Atom]) -> bool:
        """True if the atom is in ``state`` (positive) or not in it (negative)."""
        return (self.atom in state) == self.positive

    def substitute(self, binding: Mapping[str, str]) -> Literal:
        """This literal with every variable in ``binding`` replaced by its value."""
        return Literal(self.atom.substitute(binding), self.positive)

    def __str__(self) -> str:
        return str(self.atom) if self.positive else f"(not {self.atom})"


class Equality(NamedTuple):
    """``(= a b)`` (positive) or ``(not (= a b))`` between two terms."""

    left: str
    right: str
    positive: bool = True

    def substitute(self, binding: Mapping[str, str]) -> Equality:
        """This equality with every variable in ``binding`` replaced by its value."""
        return Equality(binding.get(self.left, self.left), binding.get(self.right, self.right),
                        self.positive)

    def holds(self, binding: Mapping[str, str]) -> bool:
        """True if ``binding`` makes the two terms equal (positive) or distinct (negative)."""
        same = binding.get(self.left, self.left) == binding.get(self.right, self.right)
        return same == self.positive

    def __str__(self) -> str:
        eq = f"(= {self.left} {self.right})"
        return eq if self.positive else f"(not {eq})"


class TypedName(NamedTuple):
    """A parameter or object with its type(s); several types mean ``either``."""

    name: str
    types: tuple[str, ...] = (ROOT_TYPE,)
