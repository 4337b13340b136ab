"""Greedy action elimination (Fink & Yang; Nakhost & Müller 2010) for mode S plans.

A satisficing plan found at some horizon often carries actions that do nothing
useful. For every position i, drop step i and then every later step that is no
longer applicable; if the goal still holds at the end, keep the shorter plan
(it costs no more: costs are non-negative) and continue. The result is a
subsequence of the input, so it stays valid; the solver validates it again with
the independent simulator anyway. Outside STRIPS the steps are simulated with
the reference semantics (:mod:`vbp_asp.task.semantics`); a task with a free
conditional effect (a view's, FILTER) has no determined successor, so its plan
is left as it is.
"""

from __future__ import annotations

from collections.abc import Sequence

from vbp_asp.task.model import GroundAction, Operator, Task
from vbp_asp.task.semantics import successor, unmet_goal, unmet_precondition


def eliminate_actions(task: Task, plan: Sequence[GroundAction]) -> tuple[GroundAction, ...]:
    """A valid subsequence of the valid ``plan`` without removable actions."""
    if not task.is_strips:
        return _eliminate_adl(task, tuple(plan))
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


def _eliminate_adl(task: Task, plan: tuple[GroundAction, ...]) -> tuple[GroundAction, ...]:
    if any(effect.free for action in task.actions for effect in action.effects):
        return plan
    i = 0
    while i < len(plan):
        state = set(task.init)
        kept: list[GroundAction] = []
        for index, step in enumerate(plan):
            action = task.action(step.name)
            if index == i or index > i and \
                    unmet_precondition(task, action, step.args, state) is not None:
                continue
            state = successor(task, action, step.args, state)
            kept.append(step)
        if unmet_goal(task, state) is None and task.plan_cost(kept) <= task.plan_cost(plan):
            plan = tuple(kept)
        else:
            i += 1
    return plan
