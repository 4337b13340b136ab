"""The independent plan check: simulate a plan on the full task, step by step.

This module shares no code with the ASP side on purpose: it reads only the
task model, so a bug in the encodings cannot hide itself here. It checks what
the model leaves to it, that a step names a schema and one existing object per
parameter, of one of the parameter's types (``either`` lists), and takes the
rules from the model (:mod:`vbp_asp.task.model`), reporting the first one a
plan breaks:

- the step's operator (:meth:`Action.bind`) is applicable: the first unmet
  condition (:meth:`Operator.unmet`: equalities, then the preconditions in
  schema order) is named; static predicates are true exactly where ``init``
  says so;
- the successor is :meth:`Operator.apply`: an atom both deleted and added is
  true afterwards;
- after the last step the goal holds (:meth:`Task.unmet_goal` names the first
  literal that does not);
- the cost is :meth:`Task.plan_cost` of the steps applied.

A task beyond STRIPS (``not task.is_strips``: precondition formulas, conditional
effects, goal conditions, derived predicates) is checked by the same rules as
:mod:`vbp_asp.task.semantics` defines them: the precondition and the goal on the
derived closure of the state, the successor from every effect that fires in
the state before the step. The states stay basic (no derived atoms).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

from vbp_asp.task import semantics
from vbp_asp.task.model import Action, Atom, Equality, GroundAction, Task


class ValidationReport(NamedTuple):
    """The verdict on one plan.

    ``cost`` is the cost of the steps that were applied (all of them when the
    plan is valid); ``step`` is the 1-based index of the failing step, or None
    when the plan is valid or only the goal is missed.
    """

    valid: bool
    cost: int
    message: str
    step: int | None = None


class _StepError(Exception):
    """Internal: a step that cannot be applied (message without the step prefix)."""


def validate_plan(task: Task, plan: Sequence[GroundAction]) -> ValidationReport:
    """Simulate ``plan`` from ``task.init`` and check every step and the goal."""
    if any(effect.free for action in task.actions for effect in action.effects):
        return _validate_free(task, plan)
    strips = task.is_strips
    state = set(task.init)
    for index, step in enumerate(plan, start=1):
        try:
            _apply(task, step, state, strips)
        except _StepError as exc:
            cost = task.plan_cost(plan[: index - 1])
            return ValidationReport(False, cost, f"step {index} {step}: {exc}", index)
    cost = task.plan_cost(plan)
    if strips:
        literal = task.unmet_goal(state)
        unmet = None if literal is None else f"goal literal {literal} is not satisfied"
    else:
        unmet = semantics.unmet_goal(task, state)
    if unmet is not None:
        return ValidationReport(False, cost, f"{unmet} after {len(plan)} steps")
    return ValidationReport(True, cost, f"plan valid: {len(plan)} steps, cost {cost}")


#: Most states :func:`_validate_free` follows at once.
MAX_STATES = 4096


def _validate_free(task: Task, plan: Sequence[GroundAction]) -> ValidationReport:
    """``plan`` on a view whose free conditional effects (FILTER) may or may not take
    place: valid if some choice of theirs makes every step applicable and reaches
    the goal (all choices are followed, up to MAX_STATES states at a time)."""
    states = [frozenset(task.init)]
    for index, step in enumerate(plan, start=1):
        try:
            action = _check_step(task, step)
        except _StepError as exc:
            return ValidationReport(False, task.plan_cost(plan[: index - 1]),
                                    f"step {index} {step}: {exc}", index)
        after: dict[frozenset[Atom], None] = {}
        unmet = None
        for state in states:
            unmet = semantics.unmet_precondition(task, action, step.args, state)
            if unmet is None:
                after.update(dict.fromkeys(frozenset(s) for s in semantics.successors(
                    task, action, step.args, state)))
        if not after:
            return ValidationReport(False, task.plan_cost(plan[: index - 1]),
                                    f"step {index} {step}: {unmet}", index)
        states = sorted(after, key=sorted)[:MAX_STATES]
    cost = task.plan_cost(plan)
    unmet_goals = [semantics.unmet_goal(task, state) for state in states]
    if None not in unmet_goals:
        return ValidationReport(False, cost, f"{unmet_goals[0]} after {len(plan)} steps")
    return ValidationReport(True, cost, f"plan valid: {len(plan)} steps, cost {cost}")


def simulate(task: Task, plan: Sequence[GroundAction]) -> list[frozenset[Atom]]:
    """The states the plan passes through: ``init`` first, then one per step.

    Raises ValueError (naming the step) at the first step that cannot be applied.
    The states hold the basic atoms only (no derived ones).
    """
    strips = task.is_strips
    state = set(task.init)
    states = [frozenset(state)]
    for index, step in enumerate(plan, start=1):
        try:
            _apply(task, step, state, strips)
        except _StepError as exc:
            raise ValueError(f"step {index} {step}: {exc}") from None
        states.append(frozenset(state))
    return states


def _apply(task: Task, step: GroundAction, state: set[Atom], strips: bool) -> None:
    """Turn ``state`` into the successor of ``step`` if it is applicable; else _StepError."""
    action = _check_step(task, step)
    if not strips:
        unmet_text = semantics.unmet_precondition(task, action, step.args, state)
        if unmet_text is not None:
            raise _StepError(unmet_text)
        after = semantics.successor(task, action, step.args, state)
        state.clear()
        state.update(after)
        return
    operator = action.bind(step.args)
    unmet = operator.unmet(state)
    if isinstance(unmet, Equality):
        raise _StepError(f"equality {unmet} is violated")
    if unmet is not None:
        atom = unmet.atom
        if unmet.positive:
            raise _StepError(f"precondition {atom} is false")
        raise _StepError(f"negative precondition (not {atom}) is violated: {atom} is true")
    operator.apply(state)


def _check_step(task: Task, step: GroundAction) -> Action:
    """The schema of ``step`` if it names one, with objects of fitting types; else _StepError."""
    try:
        action = task.action(step.name)
    except KeyError:
        raise _StepError(f"unknown action '{step.name}'") from None
    if len(step.args) != len(action.parameters):
        raise _StepError(
            f"wrong number of arguments: '{action.name}' takes {len(action.parameters)}, "
            f"got {len(step.args)}"
        )
    for param, obj in zip(action.parameters, step.args):
        if obj not in task.objects:
            raise _StepError(f"unknown object '{obj}'")
        if not task.has_type(obj, param.types):
            wanted = param.types[0] if len(param.types) == 1 else "(either " + " ".join(param.types) + ")"
            raise _StepError(f"object '{obj}' is not of type {wanted} (parameter {param.name})")
    return action
