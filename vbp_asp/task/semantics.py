"""The PDDL semantics of ADL and derived predicates: the plan checker's reference.

This module reads only the task model and :mod:`vbp_asp.task.formula`, never the
ASP side nor :mod:`vbp_asp.task.normal_form`, on purpose: formulas are evaluated
directly (:func:`~vbp_asp.task.formula.holds`, quantifiers over the objects of
their types), so a bug in the compilation cannot hide itself here.

- Derived predicates (:func:`derived_closure`): a state holds the basic atoms;
  the derived atoms are computed from them stratum by stratum
  (:func:`strata`: a negative dependency, read in the negation normal form of
  a body, lies in a strictly earlier stratum), each stratum as the least
  fixpoint of its rules. Several rules for one predicate are a disjunction.
- Preconditions (:func:`unmet_precondition`): the equalities, then the literal
  preconditions (in schema order), then the formulas, on the derived closure
  of the state under the parameter binding.
- Effects (:func:`successor`): every conditional effect, for every binding of
  its variables, is evaluated in the state *before* the step (with its derived
  closure); the deletes that fire and the unconditional ones are removed, then
  the adds are made (an atom both added and deleted holds). A ``free`` effect
  (FILTER's relaxation) has no determined outcome: :func:`successors` gives one
  state per choice of the free effects that may fire, :func:`successor` refuses.
- The goal (:func:`unmet_goal`): the goal literals, then ``goal_conditions``, on
  the derived closure of the final state.

Messages name the first violated part in PDDL, ground under the binding.
"""

from __future__ import annotations

import weakref
from collections.abc import Collection, Mapping
from typing import NamedTuple

from vbp_asp.task.formula import (
    Formula,
    ObjectsOf,
    bindings,
    free_variables,
    holds,
    literals,
    nnf,
    predicates,
    substitute,
    to_pddl,
    typed_variables,
)
from vbp_asp.task.model import (
    Action,
    Atom,
    ConditionalEffect,
    DerivedPredicate,
    Equality,
    Task,
)

__all__ = [
    "derived_closure",
    "effect_to_pddl",
    "strata",
    "successor",
    "successors",
    "unmet_goal",
    "unmet_precondition",
]


# -- strata ----------------------------------------------------------------------


def strata(task: Task) -> list[list[str]]:
    """The derived predicates in evaluation order, each stratum sorted by name.

    A predicate lies in a stratum no earlier than every derived predicate its
    bodies use positively and strictly later than every one they use negatively
    (signs read in :func:`~vbp_asp.task.formula.nnf`). ValueError when the rules
    are not stratified (negation through recursion).
    """
    return [list(names) for names in _semantics(task).strata]


def _strata(derived: tuple[DerivedPredicate, ...]) -> list[tuple[str, ...]]:
    names = {rule.head.predicate for rule in derived}
    edges: set[tuple[str, str, bool]] = set()  # (head, used, positively)
    for rule in derived:
        for lit in literals(nnf(rule.body)):
            if lit.atom.predicate in names:
                edges.add((rule.head.predicate, lit.atom.predicate, lit.positive))
    level = dict.fromkeys(names, 0)
    changed = True
    while changed:
        changed = False
        for head, used, positive in sorted(edges):
            need = level[used] + (0 if positive else 1)
            if level[head] < need:
                if need >= len(names):
                    raise ValueError(
                        f"the derived predicates are not stratified: {head} depends "
                        f"negatively on itself (through {used})")
                level[head] = need
                changed = True
    ordered: dict[int, list[str]] = {}
    for name in sorted(names):
        ordered.setdefault(level[name], []).append(name)
    return [tuple(ordered[k]) for k in sorted(ordered)]


# -- the per-task cache --------------------------------------------------------------


class _Rule(NamedTuple):
    """One ``:derived`` rule with its ground heads, one per binding of the parameters."""

    body: Formula
    instances: tuple[tuple[Mapping[str, str], Atom], ...]


class _Semantics:
    """What :func:`derived_closure` precomputes once per task."""

    def __init__(self, task: Task) -> None:
        # No reference to the task itself: the cache would keep it alive.
        object_types = {obj: task.types_of(obj) for obj in task.objects}
        memo: dict[tuple[str, ...], tuple[str, ...]] = {}

        def objects_of(types: tuple[str, ...]) -> tuple[str, ...]:
            """``Task.objects_of``, memoized."""
            found = memo.get(types)
            if found is None:
                found = memo[types] = tuple(sorted(
                    o for o, ts in object_types.items() if any(t in ts for t in types)))
            return found

        self.objects_of: ObjectsOf = objects_of
        self.derived = task.derived_predicates
        self.strata = _strata(task.derived)
        #: Per stratum: its rules, and for each predicate of the stratum the
        #: indices of the rules whose body mentions it (to evaluate again when
        #: an atom of it is found).
        self.rules: list[tuple[tuple[_Rule, ...], dict[str, tuple[int, ...]]]] = []
        for names in self.strata:
            members = [r for r in task.derived if r.head.predicate in names]
            triggers: dict[str, list[int]] = {}
            for index, rule in enumerate(members):
                for name in sorted(predicates(rule.body) & set(names)):
                    triggers.setdefault(name, []).append(index)
            self.rules.append((tuple(self._rule(r) for r in members),
                               {k: tuple(v) for k, v in triggers.items()}))
        self.last: tuple[frozenset[Atom], frozenset[Atom]] | None = None

    def _rule(self, rule: DerivedPredicate) -> _Rule:
        unbound = free_variables(rule.body) - {p.name for p in rule.parameters}
        if unbound:
            raise ValueError(
                f"derived rule for {rule.head} uses variables not among its parameters: "
                + " ".join(sorted(unbound)))
        instances = tuple((b, rule.head.substitute(b))
                          for b in bindings(rule.parameters, self.objects_of))
        return _Rule(rule.body, instances)

    def closure(self, state: Collection[Atom]) -> frozenset[Atom]:
        if not self.derived:
            return frozenset(state)
        basic = frozenset(a for a in state if a.predicate not in self.derived)
        if self.last is not None and self.last[0] == basic:
            return self.last[1]
        current = set(basic)
        for rules, triggers in self.rules:
            agenda: Collection[int] = range(len(rules))
            while agenda:
                found: set[str] = set()
                for index in sorted(agenda):
                    rule = rules[index]
                    for binding, head in rule.instances:
                        # Within a stratum the rules are monotone: a head once
                        # true stays true, so only the others are tried again.
                        if head not in current and holds(rule.body, current, binding,
                                                         self.objects_of):
                            current.add(head)
                            found.add(head.predicate)
                agenda = {i for name in found for i in triggers.get(name, ())}
        closed = frozenset(current)
        self.last = (basic, closed)
        return closed


_CACHE: weakref.WeakKeyDictionary[Task, _Semantics] = weakref.WeakKeyDictionary()


def _semantics(task: Task) -> _Semantics:
    cached = _CACHE.get(task)
    if cached is None:
        cached = _CACHE[task] = _Semantics(task)
    return cached


# -- states ------------------------------------------------------------------------------


def derived_closure(task: Task, state: Collection[Atom]) -> frozenset[Atom]:
    """The basic atoms of ``state`` plus every derived atom they imply (derived
    atoms already in ``state`` are ignored and computed afresh)."""
    return _semantics(task).closure(state)


def unmet_precondition(task: Task, action: Action, args: tuple[str, ...],
                       state: Collection[Atom]) -> str | None:
    """What of the precondition of ``action`` with ``args`` fails in ``state``
    (basic atoms; derived ones are computed), or None when it holds."""
    sem = _semantics(task)
    closed = sem.closure(state)
    operator = action.bind(args)
    unmet = operator.unmet(closed)
    if isinstance(unmet, Equality):
        return f"equality {unmet} is violated"
    if unmet is not None:
        atom = unmet.atom
        if unmet.positive:
            return f"precondition {atom} is false"
        return f"negative precondition (not {atom}) is violated: {atom} is true"
    for formula in action.conditions:
        if not holds(formula, closed, operator.binding, sem.objects_of):
            return f"precondition {to_pddl(substitute(formula, operator.binding))} is false"
    return None


def successor(task: Task, action: Action, args: tuple[str, ...],
              state: Collection[Atom]) -> set[Atom]:
    """The basic state after ``action`` with ``args`` in ``state`` (the
    precondition is not checked: :func:`unmet_precondition`).

    ValueError for a ``free`` conditional effect, which has no determined outcome.
    """
    outcomes = successors(task, action, args, state, free=False)
    return outcomes[0]


#: Most free effects that may take place in one step :func:`successors` branches on.
MAX_FREE = 8


def successors(task: Task, action: Action, args: tuple[str, ...], state: Collection[Atom],
               free: bool = True) -> list[set[Atom]]:
    """Every basic state ``action`` with ``args`` may lead to from ``state``: one,
    unless a ``free`` conditional effect (FILTER cut its condition: the solver
    chooses whether it takes place) may fire; then one per choice of the free
    effects whose remaining condition holds (ValueError beyond MAX_FREE of them,
    or for any free effect when ``free`` is False)."""
    sem = _semantics(task)
    binding = dict(zip(action.parameter_names, args))
    adds = [a.substitute(binding) for a in action.add_effects]
    dels = [a.substitute(binding) for a in action.del_effects]
    optional: list[tuple[list[Atom], list[Atom]]] = []
    if action.effects:
        closed = sem.closure(state)
        for effect in action.effects:
            if effect.free and not free:
                step = "(" + " ".join((action.name, *args)) + ")"
                raise ValueError(
                    f"conditional effect {effect_to_pddl(effect)} of {step} is free "
                    "(FILTER dropped part of its condition): its outcome is not determined")
            for extra in bindings(effect.variables, sem.objects_of):
                inner = {**binding, **extra}
                if _fires(effect, closed, inner, sem.objects_of):
                    fired = ([a.substitute(inner) for a in effect.add_effects],
                             [a.substitute(inner) for a in effect.del_effects])
                    if effect.free:
                        optional.append(fired)
                    else:
                        adds.extend(fired[0])
                        dels.extend(fired[1])
    if len(optional) > MAX_FREE:
        raise ValueError(f"{len(optional)} free conditional effects may take place in one "
                         f"step: more than {MAX_FREE} to choose from")
    basic = {a for a in state if a.predicate not in sem.derived}
    outcomes = []
    for choice in range(1 << len(optional)):
        chosen = [fired for bit, fired in enumerate(optional) if choice >> bit & 1]
        after = basic - {*dels, *(d for _, ds in chosen for d in ds)}
        after.update(adds, *(a for a, _ in chosen))
        outcomes.append(after)
    return outcomes


def _fires(effect: ConditionalEffect, closed: Collection[Atom], binding: Mapping[str, str],
           objects_of: ObjectsOf) -> bool:
    return (all(eq.holds(binding) for eq in effect.equalities)
            and all(lit.substitute(binding).holds(closed) for lit in effect.literals)
            and all(holds(f, closed, binding, objects_of) for f in effect.formulas))


def unmet_goal(task: Task, state: Collection[Atom]) -> str | None:
    """The first goal literal, else the first goal condition, false in ``state``
    (basic atoms; derived ones are computed) as "goal literal ... is not
    satisfied" / "goal condition ... is not satisfied"; None when the goal holds."""
    sem = _semantics(task)
    closed = sem.closure(state)
    for lit in task.goal:
        if not lit.holds(closed):
            return f"goal literal {lit} is not satisfied"
    for formula in task.goal_conditions:
        if not holds(formula, closed, {}, sem.objects_of):
            return f"goal condition {to_pddl(formula)} is not satisfied"
    return None


# -- writing -------------------------------------------------------------------------------


def effect_to_pddl(effect: ConditionalEffect) -> str:
    """``(forall (vars) (when (and cond...) (and effects...)))`` of one conditional
    effect (``forall`` left out without variables, ``when`` without a condition)."""
    condition = [*map(str, effect.literals), *map(str, effect.equalities),
                 *map(to_pddl, effect.formulas)]
    effects = [*map(str, effect.add_effects), *(f"(not {a})" for a in effect.del_effects)]
    text = "(" + " ".join(("and", *effects)) + ")" if len(effects) != 1 else effects[0]
    if condition:
        cond = "(" + " ".join(("and", *condition)) + ")" if len(condition) != 1 else condition[0]
        text = f"(when {cond} {text})"
    if effect.variables:
        text = f"(forall ({typed_variables(effect.variables)}) {text})"
    return text
