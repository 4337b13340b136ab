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

from vbp_asp.task.model import GroundAction, Operator, Task


def eliminate_actions(task: Task, plan: Sequence[GroundAction]) -> tuple[GroundAction, ...]:
    """A valid subsequence of the valid ``plan`` without removable actions."""
    current = [(step, task.action(step.name).bind(step.args)) for step in plan]
    i = 0
    while i < len(current):
        reduced = _without(task, current, i)
        if reduced is not None and _cost(task, reduced) <= _cost(task, current):
            current = reduced
        else:
            i += 1
    return tuple(step for step, _ in current)


def _without(task: Task, plan: list[tuple[GroundAction, Operator]],
             skip: int) -> list[tuple[GroundAction, Operator]] | None:
    """The plan without step ``skip`` and the later steps that became inapplicable,
    if it still reaches the goal; else None."""
    state = set(task.init)
    kept: list[tuple[GroundAction, Operator]] = []
    for index, (step, operator) in enumerate(plan):
        if index == skip:
            continue
        # The prefix before ``skip`` is applicable because the input plan is valid.
        if index > skip and not operator.applicable(state):
            continue
        operator.apply(state)
        kept.append((step, operator))
    return kept if task.unmet_goal(state) is None else None


def _cost(task: Task, plan: list[tuple[GroundAction, Operator]]) -> int:
    return task.plan_cost(step for step, _ in plan)
