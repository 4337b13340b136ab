"""Kept goal atoms: a proof that no plan reaches the goal, on ground actions.

A goal atom is *kept* when it is true initially and no usable action adds it:
a plan that deleted it could never make it true again, so no plan uses an
action that deletes it. Without those actions the delete relaxation reaches
less; an atom it no longer reaches is false in every state a plan passes, and
goal atoms whose adders it no longer reaches are kept too. The argument repeats
until the fixpoint stands still; a positive goal atom outside it means no plan
exists. Kitchen variant no_door_skill, goal grilled_bread (hot, brown and soft
bread): the toaster would dry the bread, nothing softens it again, and the
contact grill that keeps it soft cannot be opened; the delete relaxation alone
reaches all three, and mode O ran into the limit before this argument.

:func:`kept_goal_refutation` works on any hashable fluents: the goal analysis
(:mod:`vbp_asp.task.proofs`) runs it on atoms before anything is compiled,
:func:`refutes_ground` on a view's ground task (numbered fluents) after MODIFY
has restricted it, where the goal analysis of the unrestricted task does not
apply.
"""

from __future__ import annotations

from collections.abc import Collection, Hashable, Sequence
from typing import TypeVar

from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import Atom

F = TypeVar("F", bound=Hashable)

#: One ground action as (positive preconditions, adds, deletes).
Effects = tuple[Collection[F], Collection[F], Collection[F]]


def kept_goal_refutation(init: Collection[F], goals: Sequence[F],
                         actions: Sequence[Effects]) -> tuple[F, list[F]] | None:
    """A positive goal fluent that no plan over ``actions`` reaches, with the
    kept goal fluents whose deleters that rests on (module docstring), or None.
    ``actions`` should be the relaxed-reachable ones: the argument only drops
    actions, it never checks reachability from scratch before the first drop."""
    held = [goal for goal in goals if goal in init]
    if not held:
        return None
    kept: list[F] = []
    left = list(actions)
    while True:
        added = {fluent for _, adds, _ in left for fluent in adds}
        new = [goal for goal in held if goal not in added and goal not in kept]
        if not any(goal in deletes for _, _, deletes in left for goal in new):
            return None
        kept.extend(new)
        left = [action for action in left if not any(goal in action[2] for goal in kept)]
        reached, left = relaxed_fixpoint(init, left)
        for goal in goals:
            if goal not in reached:
                return goal, kept


def relaxed_fixpoint(init: Collection[F], actions: Sequence[Effects]
                     ) -> tuple[set[F], list[Effects]]:
    """The fluents and actions (of ``actions``, in their order) reachable from
    ``init`` when deletes and negative preconditions are ignored."""
    reached = set(init)
    waiting: dict[F, list[int]] = {}
    missing = []
    ready = []
    for i, (pre, _, _) in enumerate(actions):
        open_pre = set(pre) - reached
        missing.append(len(open_pre))
        for fluent in open_pre:
            waiting.setdefault(fluent, []).append(i)
        if not open_pre:
            ready.append(i)
    applied = []
    while ready:
        i = ready.pop()
        applied.append(i)
        for fluent in actions[i][1]:
            if fluent not in reached:
                reached.add(fluent)
                for j in waiting.pop(fluent, ()):
                    missing[j] -= 1
                    if not missing[j]:
                        ready.append(j)
    return reached, [actions[i] for i in sorted(applied)]


def refutes_ground(ground: GroundTask) -> tuple[str, tuple[Atom, ...]] | None:
    """Why ``ground`` (its STRIPS candidates, all relaxed-reachable) has no plan
    by the kept-goal argument, for people, with the goal atoms it rests on (the
    unreached one first, then the kept ones); None when it does not refute it
    (and always for conditional effects or derived atoms)."""
    if not ground.strips:
        return None
    init = set(ground.init)
    held = {goal for goal in ground.goal if goal in init}
    if not held or not any(held.intersection(deletes) for deletes in ground.delete):
        return None
    found = kept_goal_refutation(init, ground.goal,
                                 list(zip(ground.pre, ground.add, ground.delete)))
    if found is None:
        return None
    atoms = (ground.fluents[found[0]], *(ground.fluents[f] for f in found[1]))
    return kept_reason(atoms[0], atoms[1:]), atoms


def kept_reason(goal: object, kept: Sequence[object]) -> str:
    """The sentence that states a kept-goal refutation."""
    return (f"goal atom {goal} is unreachable once the actions that delete "
            f"{', '.join(map(str, kept))} are dropped: a plan cannot make a deleted kept "
            "goal true again (true in init, no action left adds it; delete relaxation)")
