"""Which of a view's minimal-cost plans MODIFY refines: the one with the fewest objects.

A view often has several plans of minimal cost, and the next view's cost
depends on which one MODIFY pins: every object an abstract plan uses must be
handled in the next views (fetched, carried, opened, switched on). Kitchen
0+3, view 1 (cost 4): the cola is heated by the hair dryer or by the microwave
that heats the water anyway. With the hair dryer the run ends at cost 27, with
the microwave at 24 (lama-first's cost on the full task).

:func:`fewest_objects` therefore picks, among the plans of minimal cost, one
that mentions the fewest distinct objects (Occam's razor for abstract plans).
It explores only actions that lie on some minimal-cost plan
(:func:`vbp_asp.search.alternatives.optimal_actions`), with
:func:`vbp_asp.search.best_first.best_first` as Dijkstra over pairs (state,
objects used so far) ordered by (cost, number of objects, state): cost and
objects only grow along a path, so the first goal reached minimizes the cost
first and then the objects. It is meant for small views (view 1); past
:data:`MAX_NODES` pairs it gives up and the plan stays as it is.
"""

from __future__ import annotations

from collections.abc import Sequence

from vbp_asp.search.alternatives import optimal_actions
from vbp_asp.search.best_first import best_first
from vbp_asp.search.problem import SearchProblem
from vbp_asp.task.ground import GroundTask

#: Nodes (state, objects used) the choice may look at.
MAX_NODES = 20_000


def fewest_objects(ground: GroundTask, problem: SearchProblem, cost: int,
                   plan: Sequence[int]) -> tuple[int, ...] | None:
    """A plan (action indices) of cost ``cost`` (the minimum) that mentions fewer
    distinct objects than ``plan``, or None if there is none or the spaces are too
    large to tell."""
    if not problem.searchable or problem.adl is not None:  # its object bits: STRIPS steps
        return None
    allowed = optimal_actions(problem, cost, MAX_NODES)
    if allowed is None:
        return None
    numbers: dict[str, int] = {}
    objects = [0] * len(ground.actions)
    for index in allowed | set(plan):
        for argument in ground.actions[index].args:
            objects[index] |= 1 << numbers.setdefault(argument, len(numbers))
    current = 0
    for index in plan:
        current |= objects[index]
    found = _search(problem, sorted(allowed), objects, cost)
    if found is None:
        return None
    used, steps = found
    return steps if used < current.bit_count() else None


def _search(problem: SearchProblem, allowed: list[int], objects: list[int],
            cost: int) -> tuple[int, tuple[int, ...]] | None:
    """(objects used, plan) of the plan of cost <= ``cost`` over ``allowed`` that
    is cheapest first and uses the fewest objects second; None past MAX_NODES.

    A node is a pair (state, objects used) as one number: the objects are bits
    above the task's fluents that each action adds and none deletes."""
    bound = problem.goal_bound()
    width = max(mask.bit_length() for mask in (
        problem.init, problem.goal, problem.ngoal,
        *(mask for action in problem.actions for mask in action[:4])))
    fluents = (1 << width) - 1
    steps = []
    for index in allowed:
        pre, npre, add, delete, action_cost = problem.actions[index]
        steps.append((index, (pre, npre, add | objects[index] << width, ~delete, action_cost)))

    def priority(node: int, g: int, _label: int) -> tuple[int, ...] | None:
        h = bound(node)  # the objects' bits are no goal literals
        if h is None or g + h > cost:
            return None
        state = node & fluents  # ties: as the pair (state, objects) orders
        return (g, (node >> width).bit_count(), state, -g, node)

    start = problem.init
    found = best_first(start, problem.goal, problem.ngoal, (0, 0, start, 0, start),
                       lambda _: steps, priority, max_nodes=MAX_NODES, eager_limit=True)
    if found.goal is None:
        return None
    return (found.goal >> width).bit_count(), found.plan()
