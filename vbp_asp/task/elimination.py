"""Greedy action elimination (Fink & Yang; Nakhost & Müller 2010) for mode S plans.

A satisficing plan found at some horizon often carries actions that do nothing
useful. For every position i, drop step i and then every later step that is no
longer applicable; if the goal still holds at the end, keep the shorter plan
(it costs no more: costs are non-negative) and continue. The result is a
subsequence of the input, so it stays valid; the solver validates it again with
the independent simulator anyway.
"""

from __future__ import annotations

from collections.abc import Sequence

from vbp_asp.task.model import Action, Atom, GroundAction, Task


def eliminate_actions(task: Task, plan: Sequence[GroundAction]) -> tuple[GroundAction, ...]:
    """A valid subsequence of the valid ``plan`` without removable actions."""
    schemas = {action.name: action for action in task.actions}
    current = list(plan)
    i = 0
    while i < len(current):
        reduced = _without(task, schemas, current, i)
        if reduced is not None and _cost(task, schemas, reduced) <= _cost(task, schemas, current):
            current = reduced
        else:
            i += 1
    return tuple(current)


def _without(task: Task, schemas: dict[str, Action], plan: list[GroundAction],
             skip: int) -> list[GroundAction] | None:
    """The plan without step ``skip`` and the later steps that became inapplicable,
    if it still reaches the goal; else None."""
    state = set(task.init)
    kept: list[GroundAction] = []
    for index, step in enumerate(plan):
        if index == skip:
            continue
        action = schemas[step.name]
        binding = dict(zip(action.parameter_names, step.args))
        # The prefix before ``skip`` is applicable because the input plan is valid.
        if index > skip and not _applicable(action, binding, state):
            continue
        for atom in action.del_effects:
            state.discard(atom.substitute(binding))
        for atom in action.add_effects:
            state.add(atom.substitute(binding))
        kept.append(step)
    if all((lit.atom in state) == lit.positive for lit in task.goal):
        return kept
    return None


def _applicable(action: Action, binding: dict[str, str], state: set[Atom]) -> bool:
    for eq in action.equalities:
        if (binding.get(eq.left, eq.left) == binding.get(eq.right, eq.right)) != eq.positive:
            return False
    return all((lit.atom.substitute(binding) in state) == lit.positive
               for lit in action.preconditions)


def _cost(task: Task, schemas: dict[str, Action], plan: list[GroundAction]) -> int:
    return sum(task.ground_cost(schemas[step.name], step.args) for step in plan)
