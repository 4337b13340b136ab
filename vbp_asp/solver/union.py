"""Every plan within a cost bound, as one set of actions, and a bound on the rest.

The recovering planner proves the full task's optimum through its views
(:mod:`vbp_asp.vbp.optimum`) with two questions about one view's task:

- :func:`union_within`: which ground actions occur in *some* plan of cost <=
  ``bound``? clingo's union of plans (:meth:`vbp_asp.asp.session.HorizonSession.
  plan_union`) at the horizon that holds every such plan: with every action
  costing at least ``c_min`` > 0, a plan of cost <= ``bound`` has at most
  ``bound // c_min`` steps, and every sequential plan is an ∃-step plan of its
  length. clingo chooses among the *relevant* actions only (``relevance.lp``);
  dropping the irrelevant steps of a plan leaves a plan of no higher cost, so
  the relevant part of every plan within the bound is covered, and the
  reachable irrelevant actions are added whole. The result is a superset of
  the actions of every plan within the bound -- what MODIFY may pin without
  losing one of them.
- :func:`cost_outside`: a lower bound on what the steps of any plan *outside*
  a set of schemas cost: LM-cut (admissible) on the ground task with those
  schemas' actions made free, restricted to the actions still allowed (no
  grounding per question: the ground task is read once, :func:`relevant_ground`).
"""

from __future__ import annotations

from collections.abc import Collection
from typing import NamedTuple

from vbp_asp.asp.compiler import compile_task
from vbp_asp.search.lmcut import lmcut_of
from vbp_asp.solver.prepare import arguments, base_session
from vbp_asp.solver.options import SolverOptions
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import GroundAction, Pins, Task


class Union(NamedTuple):
    """The answer of :func:`union_within`: ``exists`` is False when no plan is
    within the bound; ``why`` says what kept the set from being complete."""

    actions: frozenset[GroundAction]
    exists: bool
    complete: bool
    why: str = ""


def union_within(task: Task, pins: Pins | None, bound: int, options: SolverOptions,
                 deadline: float | None, conflicts: int | None = None) -> Union:
    """A superset of the actions of every plan of ``task`` (under ``pins``) of cost
    <= ``bound`` (module docstring); incomplete where an action is free (no step
    bound), or ``conflicts`` (all shots together) or the ``deadline``
    (``time.monotonic()``) ran out first."""
    if bound < 0:
        return Union(frozenset(), exists=False, complete=True)
    compiled = compile_task(task, pins)
    if compiled.false_static_goals:
        return Union(frozenset(), exists=False, complete=True)
    session, ground = base_session(compiled, arguments(options))
    if session.unreachable_goals(task.goal):
        return Union(frozenset(), exists=False, complete=True)
    if any(cost <= 0 for cost in ground.cost):
        return Union(frozenset(), exists=True, complete=False,
                     why="an action costs nothing, so no number of steps holds every plan")
    steps = bound // min(ground.cost, default=1)
    found = session.plan_union(bound, max(steps, 1), conflicts, deadline, extra_steps=steps)
    actions = found.actions | session.irrelevant_actions() if found.exists else frozenset()
    return Union(actions, exists=found.exists, complete=found.complete,
                 why="" if found.complete else "out of budget")


def cost_outside(ground: GroundTask, allowed: Collection[int],
                 schemas: Collection[str]) -> int | None:
    """A lower bound on the cost of the steps whose schema is not in ``schemas``
    in every plan of ``ground`` that uses only the ``allowed`` actions (indices);
    None when no such plan exists even so."""
    keep = sorted(allowed)
    sub = ground._replace(
        actions=tuple(ground.actions[i] for i in keep),
        pre=tuple(ground.pre[i] for i in keep), npre=tuple(ground.npre[i] for i in keep),
        add=tuple(ground.add[i] for i in keep), delete=tuple(ground.delete[i] for i in keep),
        cost=tuple(0 if ground.actions[i].name in schemas else ground.cost[i] for i in keep))
    return lmcut_of(sub).value


def relevant_ground(task: Task, pins: Pins | None) -> GroundTask:
    """The ground task of ``task`` (under ``pins``): its reachable actions that
    backward relevance keeps."""
    return base_session(compile_task(task, pins))[1]
