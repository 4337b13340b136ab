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
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from vbp_asp.task.model import Atom, Equality, GroundAction, Operator, Task


@dataclass(frozen=True)
class ValidationReport:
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
    state = set(task.init)
    for index, step in enumerate(plan, start=1):
        try:
            _check_step(task, step, state).apply(state)
        except _StepError as exc:
            cost = task.plan_cost(plan[: index - 1])
            return ValidationReport(False, cost, f"step {index} {step}: {exc}", index)
    cost = task.plan_cost(plan)
    literal = task.unmet_goal(state)
    if literal is not None:
        return ValidationReport(
            False, cost, f"goal literal {literal} is not satisfied after {len(plan)} steps"
        )
    return ValidationReport(True, cost, f"plan valid: {len(plan)} steps, cost {cost}")


def simulate(task: Task, plan: Sequence[GroundAction]) -> list[frozenset[Atom]]:
    """The states the plan passes through: ``init`` first, then one per step.

    Raises ValueError (naming the step) at the first step that cannot be applied.
    """
    state = set(task.init)
    states = [frozenset(state)]
    for index, step in enumerate(plan, start=1):
        try:
            _check_step(task, step, state).apply(state)
        except _StepError as exc:
            raise ValueError(f"step {index} {step}: {exc}") from None
        states.append(frozenset(state))
    return states


def _check_step(task: Task, step: GroundAction, state: set[Atom]) -> Operator:
    """The operator of ``step`` if it is applicable in ``state``; else _StepError."""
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
    operator = action.bind(step.args)
    unmet = operator.unmet(state)
    if isinstance(unmet, Equality):
        raise _StepError(f"equality {unmet} is violated")
    if unmet is not None:
        atom = unmet.atom
        if unmet.positive:
            raise _StepError(f"precondition {atom} is false")
        raise _StepError(f"negative precondition (not {atom}) is violated: {atom} is true")
    return operator
