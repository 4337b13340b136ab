"""Proofs that no plan reaches the goal, from the task alone.

:func:`analyse_goal` looks for one of these arguments, cheapest first, and
returns it as an :class:`UnsolvabilityProof` (a reason for people, the goal
literals involved for programs):

1. the goal contains an atom and its negation;
2. a goal literal on a static predicate contradicts ``init`` (no action
   changes a static atom);
3. two positive goal atoms lie in one ground group of a verified mutex
   invariant (:mod:`vbp_asp.task.invariants`);
4. a positive goal atom is outside the delete-relaxed fixpoint
   (:mod:`vbp_asp.task.reachability`);
5. a negative goal names an atom true in ``init`` that no relaxed-reachable
   action deletes;
6. a positive goal atom is outside the delete-relaxed fixpoint of the actions
   left once every action that deletes a *kept* goal atom is dropped: one true
   in ``init`` that no action left adds back (:mod:`vbp_asp.task.kept`).

Each is sound because what it rests on holds in every reachable state: static
atoms keep their ``init`` truth; an invariant is used only after it is proven
by induction over ``init`` and every action; the relaxed fixpoint contains
every reachable atom and every applicable action, so an atom it does not
reach is never true and an atom no reachable action deletes is never made
false. For 6: a plan that deleted a kept goal atom could not make it true again,
so no plan uses such an action, and what the relaxation of the others does not
reach no plan reaches (the argument repeats as the fixpoint shrinks). None of
them is complete: None means "not proven", never "solvable".
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

from vbp_asp.task.invariants import Invariant, synthesize_invariants
from vbp_asp.task.kept import kept_goal_refutation, kept_reason
from vbp_asp.task.model import Atom, GroundAction, Literal, Operator, Task
from vbp_asp.task.reachability import relaxed_reachable


class UnsolvabilityProof(NamedTuple):
    """Why no plan exists, for people (``reason``) and programs (``literals``)."""

    reason: str
    literals: tuple[Literal, ...]
    invariant: Invariant | None = None


def analyse_goal(task: Task, invariants: Sequence[Invariant] | None = None,
                 relaxation: bool = True) -> UnsolvabilityProof | None:
    """A proof that no plan reaches the goal, or None when none is found.

    Checks, cheapest first: a goal that contains an atom and its negation; goal
    literals on static predicates that ``init`` contradicts; two positive goal
    atoms in one ground group of a verified invariant (``invariants``, default
    :func:`synthesize_invariants`); positive goal atoms outside the delete
    relaxation; negative goals on atoms true in ``init`` that no reachable
    action deletes; kept goal atoms (the last four on a STRIPS task only).
    ``relaxation`` False stops before the delete relaxation: the solver reads
    checks 4-6 off clingo's grounding of the task instead
    (:mod:`vbp_asp.solver.prepare`). Every check is sound: None means "not
    proven", not "solvable".
    """
    goal = task.goal
    positive = {lit.atom for lit in goal if lit.positive}
    for lit in goal:
        if not lit.positive and lit.atom in positive:
            return UnsolvabilityProof(
                f"goal contains both {lit.atom} and {lit}", (Literal(lit.atom), lit)
            )
    for lit in goal:
        if lit.atom.predicate in task.static_predicates and not lit.holds(task.init):
            kind = "goal atom" if lit.positive else "negative goal"
            truth = "false" if lit.positive else "true"
            return UnsolvabilityProof(
                f"{kind} {lit} holds in no reachable state: "
                f"{_functional(lit.atom)} is static and {truth} in init",
                (lit,),
            )
    if not task.is_strips:  # the invariants and the relaxation below read STRIPS only
        return None
    for invariant in synthesize_invariants(task) if invariants is None else invariants:
        first: dict[tuple[str, ...], Literal] = {}
        for lit in goal:
            theta = invariant.instance(lit.atom) if lit.positive else None
            if theta is None:
                continue
            if theta in first and first[theta].atom != lit.atom:
                return UnsolvabilityProof(
                    f"goal literals {first[theta]} and {lit} are mutually exclusive "
                    f"under the verified invariant '{invariant}'",
                    (first[theta], lit),
                    invariant,
                )
            first.setdefault(theta, lit)
    if not relaxation:
        return None
    reachable, actions = relaxed_reachable(task)
    for lit in goal:
        if lit.positive and lit.atom not in reachable and lit.atom not in task.init:
            return UnsolvabilityProof(f"goal atom {lit} is unreachable (delete relaxation)", (lit,))
    negative = [lit for lit in goal if not lit.positive and lit.atom in task.init]
    if negative:
        deletable = {atom for op in _bound(task, actions) for atom in op.del_effects}
        for lit in negative:
            if lit.atom not in deletable:
                return UnsolvabilityProof(
                    f"negative goal {lit} holds in no reachable state: {lit.atom} is true "
                    "in init and no reachable action deletes it",
                    (lit,),
                )
    return _kept_goals(task, actions)


def _kept_goals(task: Task, actions: Sequence[GroundAction]) -> UnsolvabilityProof | None:
    """Check 6 of the module docstring on the relaxed-reachable ``actions``:
    drop the deleters of every kept goal atom (true in ``init``, added by no
    action left), recompute the relaxed fixpoint, repeat; a proof when a
    positive goal atom falls outside it. Until a kept atom has a deleter,
    only the effects on the predicates of goal atoms true in ``init`` are bound."""
    goals = [lit.atom for lit in task.goal if lit.positive]
    held = {atom for atom in goals if atom in task.init}
    touching = {atom.predicate for atom in held}
    effects = {}  # per schema: its effects on the predicates of held atoms
    for schema in task.actions:
        adds = [atom for atom in schema.add_effects if atom.predicate in touching]
        dels = [atom for atom in schema.del_effects if atom.predicate in touching]
        if adds or dels:
            effects[schema.name] = schema.parameter_names, adds, dels
    deleted: set[Atom] = set()
    added: set[Atom] = set()
    for step in actions:
        if step.name in effects:
            names, adds, dels = effects[step.name]
            binding = dict(zip(names, step.args))
            deleted.update(atom.substitute(binding) for atom in dels)
            added.update(atom.substitute(binding) for atom in adds)
    if not (deleted & held) - added:
        return None
    operators = _bound(task, actions)
    found = kept_goal_refutation(task.init, goals, [
        ([lit.atom for lit in op.preconditions if lit.positive], op.add_effects, op.del_effects)
        for op in operators])
    if found is None:
        return None
    goal, kept = found
    return UnsolvabilityProof(kept_reason(goal, kept), (Literal(goal), *map(Literal, kept)))


def _bound(task: Task, actions: Sequence[GroundAction]) -> list[Operator]:
    """The operators of ground ``actions``: their preconditions and effects."""
    return [task.action(step.name).bind(step.args) for step in actions]


def _functional(atom: Atom) -> str:
    """``p(a, b)``: the notation invariants use, for reasons that mention both."""
    return atom.predicate + ("(" + ", ".join(atom.args) + ")" if atom.args else "")
