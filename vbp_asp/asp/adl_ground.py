"""The ADL part of the grounded ``base``: conditional effects and derived atoms.

Read by :func:`vbp_asp.asp.grounding.read_ground_task` where the task has
conditional effects or derived predicates (``ceff/2``, ``dhead/2`` atoms of
``encodings/adl.lp``). It gives the ground task its ADL tables (the
state-space search's successor function, :mod:`vbp_asp.search.adl`) and
mode S's action order what it chains besides the STRIPS tables
(:func:`vbp_asp.asp.grounding.order_facts`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from typing import NamedTuple

import clingo
from clingo import Symbol

#: One conditional effect of a ground action: (condition, negated condition,
#: adds, deletes) as fluent numbers.
Effect = tuple[tuple[int, ...], tuple[int, ...], tuple[int, ...], tuple[int, ...]]
#: One ground rule of a derived atom: (head, body, negated body).
Rule = tuple[int, tuple[int, ...], tuple[int, ...]]


class AdlGround(NamedTuple):
    """Per action (candidate order, then :meth:`reordered`): ``effects`` (its
    conditional effects), ``touched`` (the fluents they mention), ``support``
    (the changeable basic fluents the derived atoms it reads depend on,
    transitively); ``axioms``: the live ground rules; ``derived``: the derived
    atoms; ``free``: some effect's condition was cut by FILTER (a choice)."""

    effects: tuple[tuple[Effect, ...], ...]
    touched: tuple[frozenset[int], ...]
    support: tuple[frozenset[int], ...]
    axioms: tuple[Rule, ...]
    derived: frozenset[int]
    free: bool

    def reordered(self, order: Sequence[int]) -> AdlGround:
        """The same with the actions in ``order`` (old indices)."""
        return AdlGround(tuple(self.effects[i] for i in order),
                         tuple(self.touched[i] for i in order),
                         tuple(self.support[i] for i in order), self.axioms, self.derived,
                         self.free)


def has_adl(atoms: clingo.SymbolicAtoms) -> bool:
    """True if ``base`` grounded a conditional effect or a derived atom's rule."""
    return any(True for _ in atoms.by_signature("ceff", 2)) or \
        any(True for _ in atoms.by_signature("dhead", 2))


def read_adl(atoms: clingo.SymbolicAtoms, index: dict[Symbol, int],
             fid: Callable[[Symbol], int], tables: dict[str, list[list[int]]]) -> AdlGround:
    """The conditional effects and derived atoms of the grounded ``base``
    (``index``: candidate action -> position, ``fid``: fluent numbers,
    ``tables``: the STRIPS tables by position)."""
    def pairs(name: str) -> Iterator[tuple[Symbol, Symbol]]:
        for sa in atoms.by_signature(name, 2):
            yield sa.symbol.arguments[0], sa.symbol.arguments[1]

    dead = {sa.symbol.arguments[0] for sa in atoms.by_signature("ddead", 1)}
    head = {x: fid(d) for x, d in pairs("dhead") if x not in dead}
    bodies: dict[Symbol, tuple[list[int], list[int]]] = {x: ([], []) for x in head}
    for position, name in enumerate(("dbody", "dnbody")):
        for x, f in pairs(name):
            if x in bodies:
                bodies[x][position].append(fid(f))
    axioms = tuple(sorted((head[x], tuple(sorted(pos)), tuple(sorted(neg)))
                          for x, (pos, neg) in bodies.items()))
    derived = frozenset(head.values())
    body: dict[int, set[int]] = {d: set() for d in derived}
    for d, pos, neg in axioms:
        body[d].update(pos, neg)

    effect_of = {e: a for a, e in pairs("ceff") if a in index}
    parts: dict[Symbol, tuple[list[int], ...]] = {e: ([], [], [], []) for e in effect_of}
    for position, name in enumerate(("ccond", "cncond", "cadd", "cdel")):
        for e, f in pairs(name):
            if e in parts:
                parts[e][position].append(fid(f))
    effects: list[list[Effect]] = [[] for _ in index]
    touched: list[set[int]] = [set() for _ in index]
    reads: list[set[int]] = [set() for _ in index]
    for e in sorted(parts):
        action = index[effect_of[e]]
        cond, ncond, add, delete = (tuple(sorted(p)) for p in parts[e])
        effects[action].append((cond, ncond, add, delete))
        touched[action].update(cond, ncond, add, delete)
        reads[action].update(cond, ncond)
    free = any(sa.symbol.arguments[0] in parts for sa in atoms.by_signature("cfree", 1))

    changed = {f for i, t in enumerate(touched) for f in
               (*t, *tables["add"][i], *tables["del"][i])} - derived
    closure: dict[int, frozenset[int]] = {}

    def support(atom: int) -> frozenset[int]:
        if atom not in closure:
            seen, todo = {atom}, [atom]
            while todo:
                for f in body.get(todo.pop(), ()):
                    if f not in seen:
                        seen.add(f)
                        todo.append(f)
            closure[atom] = frozenset(seen & changed)
        return closure[atom]

    supports = tuple(frozenset().union(*(support(d) for d in derived.intersection(
        {*reads[i], *tables["pre"][i], *tables["npre"][i]}))) for i in range(len(touched)))
    return AdlGround(tuple(map(tuple, effects)), tuple(frozenset(t - derived) for t in touched),
                     supports, axioms, derived, free)
