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
   action deletes.

Each is sound because what it rests on holds in every reachable state: static
atoms keep their ``init`` truth; an invariant is used only after it is proven
by induction over ``init`` and every action; the relaxed fixpoint contains
every reachable atom and every applicable action, so an atom it does not
reach is never true and an atom no reachable action deletes is never made
false. None of them is complete: None means "not proven", never "solvable".
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from vbp_asp.task.invariants import Invariant, synthesize_invariants
from vbp_asp.task.model import Atom, GroundAction, Literal, Task
from vbp_asp.task.reachability import relaxed_reachable


@dataclass(frozen=True)
class UnsolvabilityProof:
    """Why no plan exists, for people (``reason``) and programs (``literals``)."""

    reason: str
    literals: tuple[Literal, ...]
    invariant: Invariant | None = None


def analyse_goal(task: Task, invariants: Sequence[Invariant] | None = None) -> UnsolvabilityProof | None:
    """A proof that no plan reaches the goal, or None when none is found.

    Checks, cheapest first: a goal that contains an atom and its negation; goal
    literals on static predicates that ``init`` contradicts; two positive goal
    atoms in one ground group of a verified invariant (``invariants``, default
    :func:`synthesize_invariants`); positive goal atoms outside the delete
    relaxation; negative goals on atoms true in ``init`` that no reachable
    action deletes (the last three on a STRIPS task only). Every check is sound:
    None means "not proven", not "solvable".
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
    reachable, actions = relaxed_reachable(task)
    for lit in goal:
        if lit.positive and lit.atom not in reachable and lit.atom not in task.init:
            return UnsolvabilityProof(f"goal atom {lit} is unreachable (delete relaxation)", (lit,))
    negative = [lit for lit in goal if not lit.positive and lit.atom in task.init]
    if negative:
        deletable = _deletable(task, actions)
        for lit in negative:
            if lit.atom not in deletable:
                return UnsolvabilityProof(
                    f"negative goal {lit} holds in no reachable state: {lit.atom} is true "
                    "in init and no reachable action deletes it",
                    (lit,),
                )
    return None


def _deletable(task: Task, actions: Iterable[GroundAction]) -> set[Atom]:
    """Every atom some of the given ground actions deletes."""
    deleted: set[Atom] = set()
    for step in actions:
        deleted.update(task.action(step.name).bind(step.args).del_effects)
    return deleted


def _functional(atom: Atom) -> str:
    """``p(a, b)``: the notation invariants use, for reasons that mention both."""
    return atom.predicate + ("(" + ", ".join(atom.args) + ")" if atom.args else "")
