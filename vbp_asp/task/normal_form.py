"""The normal form the ASP compiler reads: literals everywhere, formulas as axioms.

A task's formulas (:mod:`vbp_asp.task.formula`: ``or``, ``forall``, ...,
the bodies of derived predicates) become rules of derived predicates
(:class:`Axiom`), so that every precondition, goal and effect condition is a
conjunction of literals again, as the STRIPS encodings expect, and the
axioms are rules per step in ASP (``encodings/derived.lp``):

- a formula conjunct that is no literal is replaced by one atom of a new
  *auxiliary* derived predicate over the formula's free variables (its name
  holds ``@``, which no PDDL name can);
- the rules of a derived predicate are read off the negation normal form
  (negation only on atoms): a disjunction gives one rule per disjunct, an
  ``exists`` gives rule variables, a conjunction one body;
- a ``forall`` is the negation of an auxiliary ``exists`` of its negated
  body, as in Fast Downward: ``(forall (?r) (imply (requires ?w ?r)
  (committed ?r ?w)))`` is ``not aux(?w)`` with ``aux(?w) :- requires(?w,?r),
  not committed(?r,?w)``, grounded only where the static guard holds (on
  IPC assembly-1 the ground fluents drop from 36 716 to 335). Inside the rules of a
  derived predicate whose recursion the forall's body takes part in, that
  negation would break the stratification, so there the forall stays a
  *universal* body element instead (``holds(F,t) : dbody(X,F)`` over every
  object of the type: a conditional literal, not a negation).

Nothing is expanded over objects here, so the size of the normal form is
that of the formulas; the grounder instantiates only what is reachable.
Negation stays where the formula has it, so the rules are stratified exactly
when the task's are (the parser checks that; the auxiliary predicates only
occur positively).
"""

from __future__ import annotations

import functools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

from vbp_asp.task.formula import (
    And, Eq, Exists, Forall, Formula, Lit, Or, free_variables, nnf, predicates, simplify,
    substitute)
from vbp_asp.task.graph import derived_dependencies
from vbp_asp.task.model import (
    Atom, ConditionalEffect, Equality, Literal, Predicate, Task, TypedName)


class Axiom(NamedTuple):
    """``head :- literals, equalities, universal``: one rule of a derived predicate.

    ``variables`` are the head's variables then the rule's own (from ``exists``),
    typed; ``universal`` holds ``(variables, literal)``: the literal for every
    object of the variables' types.
    """

    head: Atom
    variables: tuple[TypedName, ...]
    literals: tuple[Literal, ...] = ()
    equalities: tuple[Equality, ...] = ()
    universal: tuple[tuple[tuple[TypedName, ...], Literal], ...] = ()


@dataclass(frozen=True)
class NormalForm:
    """The task's formulas as literals and axioms.

    ``preconditions[a]``: the literals that replace schema ``a``'s precondition
    formulas; ``effects[a]``: its conditional effects with literal conditions
    (``formulas`` empty, forall variables renamed apart from the parameters);
    ``goal``: the literals that replace the goal formulas; ``auxiliary``: the
    signatures of the auxiliary predicates.
    """

    axioms: tuple[Axiom, ...] = ()
    preconditions: Mapping[str, tuple[Literal, ...]] = field(default_factory=dict)
    effects: Mapping[str, tuple[ConditionalEffect, ...]] = field(default_factory=dict)
    goal: tuple[Literal, ...] = ()
    auxiliary: Mapping[str, Predicate] = field(default_factory=dict)

    @property
    def derived_predicates(self) -> frozenset[str]:
        """Every predicate with rules: the task's derived ones and the auxiliary ones."""
        return frozenset(axiom.head.predicate for axiom in self.axioms) | frozenset(
            self.auxiliary)


@functools.lru_cache(maxsize=64)
def normal_form(task: Task) -> NormalForm:
    """The normal form of ``task`` (cached per task object)."""
    builder = _Builder()
    cycles = _cycles(task)
    for derived in task.derived:
        scope = {p.name: p.types for p in derived.parameters}
        builder.cycle = cycles[derived.head.predicate]
        builder.define(derived.head, nnf(derived.body), scope)
    builder.cycle = frozenset()
    preconditions: dict[str, tuple[Literal, ...]] = {}
    effects: dict[str, tuple[ConditionalEffect, ...]] = {}
    for action in task.actions:
        scope = {p.name: p.types for p in action.parameters}
        if action.conditions:
            preconditions[action.name] = builder.literals(action.conditions, scope)
        if action.effects:
            effects[action.name] = tuple(builder.effect(e, scope) for e in action.effects)
    goal = builder.literals(task.goal_conditions, {}) if task.goal_conditions else ()
    return NormalForm(tuple(builder.axioms), preconditions, effects, goal, builder.auxiliary)


Scope = Mapping[str, tuple[str, ...]]


class _Builder:
    def __init__(self) -> None:
        self.axioms: list[Axiom] = []
        self.auxiliary: dict[str, Predicate] = {}
        self.fresh = 0
        #: The derived predicates recursive with the one being defined (a forall
        #: over them must not become a negation).
        self.cycle: frozenset[str] = frozenset()

    # -- conjunctions of literals -------------------------------------------------

    def literals(self, formulas: Sequence[Formula], scope: Scope) -> tuple[Literal, ...]:
        """Literals equivalent to the conjunction of ``formulas`` (auxiliary atoms
        for what is not a literal; an equality also becomes one)."""
        out: list[Literal] = []
        for formula in formulas:
            for item in _conjuncts(simplify(nnf(formula))):
                if isinstance(item, Lit):
                    out.append(item.literal)
                elif isinstance(item, Forall):  # not exists: an auxiliary atom negated
                    out.append(self._not_exists(item, scope))
                else:
                    out.append(self.auxiliary_atom(item, scope))
        return tuple(dict.fromkeys(out))

    def effect(self, effect: ConditionalEffect, scope: Scope) -> ConditionalEffect:
        """``effect`` with its formulas as auxiliary literals and its variables
        renamed apart from the action's parameters (``?x`` -> ``?x@N``)."""
        renaming: dict[str, str] = {}
        variables = []
        for v in effect.variables:
            name = v.name
            if name in scope or name in renaming.values():
                name = self._fresh_variable(v.name)
            renaming[v.name] = name
            variables.append(TypedName(name, v.types))
        inner = {**scope, **{v.name: v.types for v in variables}}
        formulas = tuple(substitute(f, renaming) for f in effect.formulas)
        extra = self.literals(formulas, inner) if formulas else ()
        return ConditionalEffect(
            variables=tuple(variables),
            literals=(*(lit.substitute(renaming) for lit in effect.literals), *extra),
            equalities=tuple(e.substitute(renaming) for e in effect.equalities),
            add_effects=tuple(a.substitute(renaming) for a in effect.add_effects),
            del_effects=tuple(a.substitute(renaming) for a in effect.del_effects),
            free=effect.free)

    def auxiliary_atom(self, formula: Formula, scope: Scope) -> Literal:
        """A positive literal of a new auxiliary predicate defined as ``formula``
        (in negation normal form) over its free variables in ``scope``."""
        free = free_variables(formula)
        params = tuple(TypedName(v, scope[v]) for v in scope if v in free)
        self.fresh += 1
        kind = type(formula).__name__.lower()
        name = f"{kind}@{self.fresh}"
        self.auxiliary[name] = Predicate(name, params)
        head = Atom(name, tuple(p.name for p in params))
        self.define(head, formula, {p.name: p.types for p in params})
        return Literal(head, True)

    # -- rules --------------------------------------------------------------------

    def define(self, head: Atom, formula: Formula, scope: Scope) -> None:
        """Add the rules ``head :- formula`` (``formula`` in negation normal form)."""
        formula = simplify(formula)
        if isinstance(formula, Or):
            for item in formula.items:
                self.define(head, item, scope)
            return
        rule = _Rule(dict(scope))
        self._body(formula, rule)
        variables = tuple(TypedName(v, t) for v, t in rule.scope.items())
        self.axioms.append(Axiom(head, variables, tuple(dict.fromkeys(rule.literals)),
                                 tuple(dict.fromkeys(rule.equalities)),
                                 tuple(dict.fromkeys(rule.universal))))

    def _body(self, formula: Formula, rule: _Rule) -> None:
        if isinstance(formula, Lit):
            rule.literals.append(formula.literal)
        elif isinstance(formula, Eq):
            rule.equalities.append(formula.equality)
        elif isinstance(formula, And):
            for item in formula.items:
                self._body(item, rule)
        elif isinstance(formula, Exists):
            renaming = {}
            for v in formula.variables:
                name = self._fresh_variable(v.name) if v.name in rule.scope else v.name
                renaming[v.name] = name
                rule.scope[name] = v.types
            self._body(substitute(formula.body, renaming), rule)
        elif isinstance(formula, Forall) and self.cycle.isdisjoint(predicates(formula)):
            rule.literals.append(self._not_exists(formula, rule.scope))
        elif isinstance(formula, Forall):
            self._universal(formula, rule)
        else:  # a disjunction inside a conjunction
            rule.literals.append(self.auxiliary_atom(formula, rule.scope))

    def _not_exists(self, formula: Forall, scope: Scope) -> Literal:
        """``not aux`` with ``aux`` the existential closure of the negated body."""
        negated = Exists(formula.variables, nnf(formula.body, False))
        return Literal(self.auxiliary_atom(negated, scope).atom, False)

    def _universal(self, formula: Forall, rule: _Rule) -> None:
        renaming = {}
        inner = dict(rule.scope)
        for v in formula.variables:
            name = self._fresh_variable(v.name) if v.name in inner else v.name
            renaming[v.name] = name
            inner[name] = v.types
        bound = tuple(TypedName(renaming[v.name], v.types) for v in formula.variables)
        for item in _conjuncts(simplify(substitute(formula.body, renaming))):
            literal = item.literal if isinstance(item, Lit) else \
                self.auxiliary_atom(item, inner)
            # Every bound variable stays: over an empty type the forall holds.
            rule.universal.append((bound, literal))

    def _fresh_variable(self, name: str) -> str:
        self.fresh += 1
        return f"{name}@{self.fresh}"


@dataclass
class _Rule:
    scope: dict[str, tuple[str, ...]]
    literals: list[Literal] = field(default_factory=list)
    equalities: list[Equality] = field(default_factory=list)
    universal: list[tuple[tuple[TypedName, ...], Literal]] = field(default_factory=list)


def _cycles(task: Task) -> dict[str, frozenset[str]]:
    """Each derived predicate's strongly connected component in the graph of which
    derived predicate's rules mention which."""
    needs = derived_dependencies(task)
    return {p: frozenset({p, *(q for q in mentioned if q in needs and p in needs[q])})
            for p, mentioned in needs.items()}


def _conjuncts(formula: Formula) -> tuple[Formula, ...]:
    return formula.items if isinstance(formula, And) else (formula,)
