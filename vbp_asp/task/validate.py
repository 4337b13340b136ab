"""The independent plan check: simulate a plan on the full task, step by step.

This module shares no code with the ASP side on purpose: it reads only the
task model, so a bug in the encodings cannot hide itself here. Semantics
(STRIPS with negative preconditions, equality and action costs):

- a step names a schema and one object per parameter; each object must exist
  and belong to one of the parameter's types (``either`` lists);
- equalities ``(= ?x ?y)`` / ``(not (= ?x ?y))`` must hold for the binding;
- positive preconditions must be true and negative ones false in the current
  state (static predicates are true exactly where ``init`` says so);
- the successor is ``(state - deletes) | adds``: an atom both deleted and
  added is true afterwards;
- after the last step every goal literal must hold;
- the cost is the sum of :meth:`Task.ground_cost` over the steps.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from vbp_asp.task.model import Action, Atom, GroundAction, Task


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
    cost = 0
    for index, step in enumerate(plan, start=1):
        try:
            action = _check_step(task, step, state)
        except _StepError as exc:
            return ValidationReport(False, cost, f"step {index} {step}: {exc}", index)
        _apply(action, step.args, state)
        cost += task.ground_cost(action, step.args)
    for literal in task.goal:
        if (literal.atom in state) != literal.positive:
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
            action = _check_step(task, step, state)
        except _StepError as exc:
            raise ValueError(f"step {index} {step}: {exc}") from None
        _apply(action, step.args, state)
        states.append(frozenset(state))
    return states


def _check_step(task: Task, step: GroundAction, state: set[Atom]) -> Action:
    """The schema of ``step`` if it is applicable in ``state``; else _StepError."""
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
    binding = dict(zip(action.parameter_names, step.args))
    for eq in action.equalities:
        same = binding.get(eq.left, eq.left) == binding.get(eq.right, eq.right)
        if same != eq.positive:
            raise _StepError(f"equality {eq} is violated")
    for literal in action.preconditions:
        atom = literal.atom.substitute(binding)
        if literal.positive and atom not in state:
            raise _StepError(f"precondition {atom} is false")
        if not literal.positive and atom in state:
            raise _StepError(f"negative precondition (not {atom}) is violated: {atom} is true")
    return action


def _apply(action: Action, args: tuple[str, ...], state: set[Atom]) -> None:
    """Delete, then add (so an atom both deleted and added stays true)."""
    binding = dict(zip(action.parameter_names, args))
    for atom in action.del_effects:
        state.discard(atom.substitute(binding))
    for atom in action.add_effects:
        state.add(atom.substitute(binding))
